// One pyramid level of B', synthesised in scan-line order: Image Analogies' BestMatch for every
// pixel, or, for a video frame after the first, the seed paper's choice per pixel between a full
// search, a shortcut search in a subtree of the ANN tree, and a copy of the previous match.
#pragma once
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>

#include "engine/features.hpp"
#include "engine/motion.hpp"
#include "engine/style_model.hpp"

namespace analogies {

enum class PixelMode : uint8_t {
    FirstFrame = 0,  // plain Image Analogies (a still, the first frame, or --independent)
    Full = 1,        // coh < eps1: BestMatch over the whole index
    Shortcut = 2,    // eps1 <= coh < eps2: the global step in the subtree near the previous match
    Copy = 3,        // coh >= eps2: s_t(p) = s_t-1(prev(p)), no search
};
constexpr int kPixelModes = 4;

struct LevelStats {
    cv::Size size;
    double motion_ms = 0.0;
    double synthesis_ms = 0.0;
    int pixels = 0;
    int coherent_pixels = 0;  // searched pixels whose match came from the coherence candidate
    std::array<int, kPixelModes> mode_pixels{};
};

// Thresholds of the coherence-preserving search (ALGORITHM.md 2c, 2d).
struct CoherenceThresholds {
    float eps1 = 0.3f;
    float eps2 = 0.8f;
    float tau = 6.0f;  // largest luminance change (0-255) that still counts as unchanged
    int n = 5;         // neighbourhood of coh, and of the motion estimate
};

// What the previous frame left at this level, and the motion from it.
struct PreviousLevel {
    const cv::Mat& unfiltered;  // B_t-1,l (CV_32F)
    const cv::Mat& filtered;    // B'_t-1,l (CV_32F)
    const cv::Mat& source_map;  // s_t-1,l (CV_32S, row-major into A_l)
    const MotionField& motion;  // prev(p) of this frame into that one
    CoherenceThresholds thresholds;
};

// Subtree size for the shortcut search: a share of |A_l| that falls from 1/4 at coh = eps1 to
// 1/256 as coh reaches eps2 (log-linear, so the depth grows in proportion to coh as in the
// paper), and never below 4 leaves.
int shortcutSubtreeSize(int points, float coh, float eps1, float eps2);

// target.filtered must start as a copy of target.unfiltered (see the .cpp). previous: null for
// a first frame. Writes s_l into source_map and each pixel's PixelMode into modes.
void synthesizeLevel(const SourceLevel& source, LevelPlanes& target, cv::Mat& source_map, cv::Mat& modes,
                     float coherence_factor, const PreviousLevel* previous, LevelStats& stats);

}  // namespace analogies

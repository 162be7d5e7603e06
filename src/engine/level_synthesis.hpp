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

// Thresholds of the coherence-preserving search (docs/ALGORITHM.md 2c, 2d).
struct CoherenceThresholds {
    float eps1 = 0.3f;
    float eps2 = 0.8f;
    float tau = 6.0f;  // largest luminance change (0-255) that still counts as unchanged
    int n = 5;         // neighbourhood of coh, and of the motion estimate
    // Largest change, per axis, of r's position relative to p that still counts as kept (0: the
    // paper's exact rule; see docs/DEPARTURES.md): a camera that turns or zooms moves
    // neighbouring pixels by whole displacements one apart.
    int slack_px = 1;
    // Offer s_t-1(prev(p)) as one more coherence candidate to searched pixels (docs/ALGORITHM.md 3).
    bool temporal_candidate = true;
};

// What the previous frame left at this level, and the motion from it.
struct PreviousLevel {
    const cv::Mat& unfiltered;  // B_t-1,l (CV_32F)
    const cv::Mat& filtered;    // B'_t-1,l (CV_32F)
    const cv::Mat& source_map;  // s_t-1,l (CV_32S, row-major into A_l)
    const MotionField& motion;  // prev(p) of this frame into that one
    CoherenceThresholds thresholds;
};

// coh(p) of docs/ALGORITHM.md 2c: the share of p's n x n neighbourhood (inside the frame) whose
// pixels r kept their position relative to p (within slack_px), their input luminance, and, where
// r is already synthesised in this frame (before p in scan order), their filtered luminance.
// Pixels with no correspondence score 0.
//
// The first two conditions read only B_t, B_t-1 and the motion: they are counted for every pixel
// at once, in parallel, before the scan. The third is read as the scan goes: synthesised(r) notes
// whether r's B'_t moved more than tau from B'_t-1(prev(r)), and coh(p) takes off the counted
// neighbours that did. A copied r never did (its B'_t is that B'_t-1), so where every neighbour
// before p was copied, coh(p) is its count alone.
class CoherenceDegree {
public:
    CoherenceDegree(const PreviousLevel& previous, const LevelPlanes& target);
    // Once every pixel of p's n x n window before p in scan order has been passed to synthesised().
    float operator()(int x, int y) const;
    // target.filtered at (x, y) is written. One thread a row, rows in the scan's wavefront order.
    void synthesised(int x, int y);

private:
    bool keptRelativeTo(int rx, int ry, cv::Vec2s d) const;  // r's position and luminance kept

    const PreviousLevel& prev_;
    const LevelPlanes& target_;
    int w_, h_, radius_;
    cv::Mat stable_;          // CV_8U: r has a correspondence and its input luminance is unchanged
    cv::Mat kept_;            // CV_8U: neighbours of p that are stable and moved as p did
    cv::Mat changed_before_;  // CV_32S, w + 1 a row: synthesised pixels left of x whose B' changed
};

// Subtree size for the shortcut search. The paper sets the subtree's depth in proportion to
// coh; FLANN's trees are far from balanced, so the depth is read as the size a balanced tree of
// leaves would have there: |A_l|^(1 - coh) * leaf^coh (all of A_l at coh 0, one leaf at 1), and
// never below two leaves.
int shortcutSubtreeSize(int points, float coh);

// target.filtered must start as a copy of target.unfiltered (see the .cpp). kappa_share: empty,
// or the share of the kappa term of coherence_factor that holds at each pixel (CV_32F; see
// structure.hpp). previous: null for a first frame. coarser_source_map: null, or s_l-1 of this
// frame, whose matches upsampled are then the global candidates of the full and shortcut
// searches in place of the ANN search (FinestCandidate::Coarser; a first frame keeps the search).
// Writes s_l into source_map and each pixel's PixelMode into modes.
void synthesizeLevel(const SourceLevel& source, LevelPlanes& target, cv::Mat& source_map, cv::Mat& modes,
                     float coherence_factor, const cv::Mat& kappa_share, const PreviousLevel* previous,
                     LevelStats& stats, const cv::Mat* coarser_source_map = nullptr);

}  // namespace analogies

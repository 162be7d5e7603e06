// The temporal method against its frame-by-frame baseline on one clip and one style: the
// figures of docs/QUALITY.md (flicker on static pixels, warping error, fidelity to a known filter),
// the mode shares and the speed. Shared by `analogies bench quality` and the tests.
#pragma once
#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/temporal_synthesizer.hpp"
#include "eval/video_metrics.hpp"

namespace analogies {

using Filter = std::function<cv::Mat(const cv::Mat&)>;
// Sees every frame of the temporal run: its index and what the synthesizer made of it.
using FrameObserver = std::function<void(size_t t, const FrameResult& result)>;

// The temporal bars of docs/QUALITY.md and the issues: `analogies bench quality` prints each figure
// beside its bar (exit code 3 where any is missed), and the quality tests assert them.
struct TemporalBars {
    static constexpr double kFlickerMax = 0.2;         // flicker on static pixels, over --independent
    static constexpr double kWarpMax = 0.7;            // warping error, over --independent
    static constexpr double kFidelityLossMax_db = 1.0;  // a learned filter's PSNR, below --independent's
    static constexpr double kStaticCopyMin = 0.7;      // the copy path's share on a static camera
};

struct RunFigures {
    Flicker flicker;
    double warping_error = 0.0;
    double fidelity_db = 0.0;  // mean PSNR of B'_t against f(B_t); 0 where no filter is known
    double copy_share = 0.0, shortcut_share = 0.0, full_share = 0.0;  // over frames 2.., all levels
    double median_frame_ms = 0.0;  // over frames 2..
};

struct ClipQuality {
    RunFigures temporal, independent;
    double input_warping_error = 0.0;  // the footage's own, for scale
    double valid_flow_share = 0.0;

    // Temporal over independent; NaN where the baseline's figure is 0 or NaN (nothing to compare with).
    double flickerRatio() const;
    double warpRatio() const;
};

// Runs both methods over `frames` (BGR 8-bit, one size). filter: the known f behind A' = f(A),
// or empty for a painted style (fidelity is then not measured).
ClipQuality evaluateClip(const std::vector<cv::Mat>& frames, const cv::Mat& a, const cv::Mat& a_prime,
                         const TemporalParams& params, const Filter& filter = {},
                         const FrameObserver& observe_temporal = {});

}  // namespace analogies

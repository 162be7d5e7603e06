#include "eval/clip_quality.hpp"

#include <algorithm>
#include <limits>

#include "eval/metrics.hpp"
#include "eval/video_metrics.hpp"

namespace analogies {
namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

RunFigures run(const std::vector<cv::Mat>& frames, const cv::Mat& a, const cv::Mat& a_prime,
               const TemporalParams& params, const ReferenceFlow& flow, const Filter& filter,
               const FrameObserver& observe) {
    TemporalSynthesizer synthesizer(a, a_prime, params);
    std::vector<cv::Mat> outputs;
    std::vector<double> frame_ms;
    std::array<long, kPixelModes> modes{};
    double psnr_sum = 0.0;
    for (size_t t = 0; t < frames.size(); ++t) {
        FrameResult r = synthesizer.process(frames[t]);
        if (t > 0) {
            frame_ms.push_back(r.stats.total_ms);
            const auto pixels = r.stats.modePixels();
            for (int m = 0; m < kPixelModes; ++m) modes[m] += pixels[m];
        }
        if (filter) psnr_sum += psnrLuma(r.output, filter(frames[t]));
        if (observe) observe(t, r);
        outputs.push_back(r.output);
    }
    RunFigures f;
    f.flicker = staticFlicker(frames, outputs);
    f.warping_error = flow.warpingError(outputs);
    f.fidelity_db = filter ? psnr_sum / frames.size() : 0.0;
    long all = 0;
    for (long m : modes) all += m;
    if (all) {
        f.copy_share = static_cast<double>(modes[static_cast<int>(PixelMode::Copy)]) / all;
        f.shortcut_share = static_cast<double>(modes[static_cast<int>(PixelMode::Shortcut)]) / all;
        f.full_share = static_cast<double>(modes[static_cast<int>(PixelMode::Full)] +
                                           modes[static_cast<int>(PixelMode::FirstFrame)]) / all;
    }
    f.median_frame_ms = median(frame_ms);
    return f;
}

}  // namespace

double ClipQuality::flickerRatio() const {
    return independent.flicker.mean_change > 0 ? temporal.flicker.mean_change / independent.flicker.mean_change
                                               : std::numeric_limits<double>::quiet_NaN();
}

double ClipQuality::warpRatio() const {
    return independent.warping_error > 0 ? temporal.warping_error / independent.warping_error
                                         : std::numeric_limits<double>::quiet_NaN();
}

ClipQuality evaluateClip(const std::vector<cv::Mat>& frames, const cv::Mat& a, const cv::Mat& a_prime,
                         const TemporalParams& params, const Filter& filter, const FrameObserver& observe_temporal) {
    const ReferenceFlow flow(frames);
    ClipQuality q;
    q.input_warping_error = flow.warpingError(frames);
    q.valid_flow_share = flow.validShare();
    TemporalParams temporal = params, independent = params;
    temporal.temporal = true;
    independent.temporal = false;
    q.temporal = run(frames, a, a_prime, temporal, flow, filter, observe_temporal);
    q.independent = run(frames, a, a_prime, independent, flow, filter, {});
    return q;
}

}  // namespace analogies

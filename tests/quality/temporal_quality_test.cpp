// The seed paper's temporal coherence against the frame-by-frame baseline (issue 3), on a
// static-camera clip and a handheld one, with the bundled painted style and a learned blur.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "eval/clip_quality.hpp"
#include "eval/known_filters.hpp"
#include "io/image_io.hpp"
#include "style/style_folder.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

struct Clip {
    const char* name;
    const char* path;
    int frames;
};
const Clip kStatic{"vtest", "video/vtest.avi", 60};
const Clip kHandheld{"realshort", "video/realshort.mp4", 36};
// A webcam in a dim room (MJPEG, 160x120): a still background under heavy noise, a face that moves.
const Clip kWebcam{"webcam", "video/kphotoalbum_movie.avi", 30};

void print(const char* clip, const char* style, const ClipQuality& q) {
    std::printf(
        "%-9s %-6s flicker %.3f vs %.3f (x%.3f)  warp %.2f vs %.2f (x%.3f, input %.2f, %.0f%% valid)  "
        "copy %.1f%% shortcut %.1f%% full %.1f%%  %.0f vs %.0f ms/frame",
        clip, style, q.temporal.flicker.mean_change, q.independent.flicker.mean_change, q.flickerRatio(),
        q.temporal.warping_error, q.independent.warping_error, q.warpRatio(), q.input_warping_error,
        100 * q.valid_flow_share, 100 * q.temporal.copy_share, 100 * q.temporal.shortcut_share,
        100 * q.temporal.full_share, q.temporal.median_frame_ms, q.independent.median_frame_ms);
    if (q.temporal.fidelity_db > 0)
        std::printf("  fidelity %.2f vs %.2f dB", q.temporal.fidelity_db, q.independent.fidelity_db);
    std::printf("\n");
}

ClipQuality paintedStyle(const Clip& clip, float motion_smoothness = TemporalParams().motion_smoothness) {
    const std::vector<cv::Mat> frames = test::loadClip(clip.path, clip.frames, test::kQualitySize);
    EXPECT_EQ(static_cast<int>(frames.size()), clip.frames);
    const StyleFolder style = openStyleFolder(std::string(ANALOGIES_STYLES_DIR) + "/oil");
    TemporalParams params;
    applyStyleSettings(style.settings, params);
    params.motion_smoothness = motion_smoothness;
    const ClipQuality q = evaluateClip(frames, readImage(style.aPath()), readImage(style.aPrimePath()), params);
    print(clip.name, "oil", q);
    return q;
}

ClipQuality learnedBlur(const Clip& clip) {
    const std::vector<cv::Mat> frames = test::loadClip(clip.path, clip.frames, test::kQualitySize);
    const cv::Mat a = test::loadPhoto("stills/baboon.jpg", test::kQualitySize);
    TemporalParams params;
    params.analogy.kappa = 0.0f;
    params.analogy.color = ColorMode::Luminance;
    const ClipQuality q = evaluateClip(frames, a, gaussianBlur(a), params, gaussianBlur);
    print(clip.name, "blur", q);
    return q;
}

// Each test asserts the bars that the method reaches. The ones it misses (flicker on the
// handheld clip and on the learned blur, the handheld blur's warping error) are printed here and
// by `analogies bench quality`, beside their bars, and not asserted in a looser form.

TEST(TemporalQuality, StaticCameraPaintedStyle) {
    const ClipQuality q = paintedStyle(kStatic);
    EXPECT_LE(q.flickerRatio(), TemporalBars::kFlickerMax);
    EXPECT_LE(q.warpRatio(), TemporalBars::kWarpMax);
    EXPECT_GE(q.temporal.copy_share, TemporalBars::kStaticCopyMin)
        << "the copy path should take most pixels on a static camera";
}

TEST(TemporalQuality, HandheldPaintedStyle) {
    const ClipQuality q = paintedStyle(kHandheld);
    EXPECT_LE(q.warpRatio(), TemporalBars::kWarpMax);
}

// --motion-smoothness for a noisy camera: the noise no longer moves the still background's
// matches, so it is copied and stops flickering.
TEST(TemporalQuality, ANoisyWebcamsStillBackgroundIsCopiedWithMotionSmoothness) {
    const ClipQuality plain = paintedStyle(kWebcam), smooth = paintedStyle(kWebcam, 0.5f);
    EXPECT_GT(smooth.temporal.copy_share, plain.temporal.copy_share + 0.1);
    EXPECT_LE(smooth.temporal.flicker.mean_change, 0.5 * plain.temporal.flicker.mean_change);
    EXPECT_LE(smooth.flickerRatio(), TemporalBars::kFlickerMax);
}

TEST(TemporalQuality, StaticCameraLearnedBlurKeepsFidelity) {
    const ClipQuality q = learnedBlur(kStatic);
    EXPECT_GE(q.temporal.fidelity_db, q.independent.fidelity_db - TemporalBars::kFidelityLossMax_db);
    EXPECT_LE(q.warpRatio(), TemporalBars::kWarpMax);
    EXPECT_GE(q.temporal.copy_share, TemporalBars::kStaticCopyMin);
}

TEST(TemporalQuality, HandheldLearnedBlurKeepsFidelity) {
    const ClipQuality q = learnedBlur(kHandheld);
    EXPECT_GE(q.temporal.fidelity_db, q.independent.fidelity_db - TemporalBars::kFidelityLossMax_db);
}

}  // namespace
}  // namespace analogies

// Painted keyframes (issue 24), with paintings made by a known filter: A' = f(A) on the clip's own
// frames, B' scored against f(B) on the frames between them.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "engine/keyframes.hpp"
#include "eval/known_filters.hpp"
#include "eval/metrics.hpp"
#include "eval/video_metrics.hpp"
#include "io/frame_spool.hpp"
#include "io/video_io.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

// The bundled demo clip: handheld, 36 frames.
const cv::Size kDemoSize(160, 120);

struct SpooledClip {
    std::vector<cv::Mat> frames;
    std::unique_ptr<FrameSpool> spool = std::make_unique<FrameSpool>(kDemoSize, CV_8UC3, "the clip's frames");
};

SpooledClip readDemo() {
    SpooledClip clip;
    VideoReader reader(test::demoClip());
    for (cv::Mat frame; reader.read(frame);) {
        cv::resize(frame, frame, kDemoSize, 0, 0, cv::INTER_AREA);
        clip.spool->put(static_cast<int>(clip.frames.size()), frame);
        clip.frames.push_back(frame);
    }
    return clip;
}

TemporalParams blurParams() {
    TemporalParams params;
    params.analogy.kappa = 0.0f;
    params.analogy.color = ColorMode::Luminance;
    return params;
}

// Each frame's FrameStats::cut, from the last stylize().
std::vector<bool> cuts;

std::vector<cv::Mat> stylize(SpooledClip& clip, const std::vector<int>& keyframe_frames) {
    cuts.clear();
    std::vector<Keyframe> keyframes;
    for (int k : keyframe_frames) keyframes.push_back({k, gaussianBlur(clip.frames[k])});
    FrameSpool scratch(kDemoSize, CV_8UC(5), "the backward runs' frames");
    KeyframeSynthesizer synthesizer(keyframes, blurParams(), *clip.spool, static_cast<int>(clip.frames.size()),
                                    scratch);
    std::vector<cv::Mat> out;
    for (FrameResult result; synthesizer.next(result);) {
        EXPECT_EQ(result.stats.frame, static_cast<int>(out.size()));
        cuts.push_back(result.stats.cut);
        out.push_back(result.output.clone());
    }
    return out;
}

double meanPsnr(const std::vector<cv::Mat>& out, const std::vector<cv::Mat>& frames, size_t from, size_t to) {
    double sum = 0.0;
    for (size_t t = from; t < to; ++t) sum += psnrLuma(out[t], gaussianBlur(frames[t]));
    return sum / static_cast<double>(to - from);
}

TEST(Keyframes, TwoKeyframesBeatOneFarFromTheFirstAndEachReproducesItsPainting) {
    SpooledClip clip = readDemo();
    const int last = static_cast<int>(clip.frames.size()) - 1;
    ASSERT_GE(last, 30);
    const std::vector<cv::Mat> one = stylize(clip, {0}), two = stylize(clip, {0, last});
    ASSERT_EQ(one.size(), clip.frames.size());
    ASSERT_EQ(two.size(), clip.frames.size());

    // The far third of the clip from the first keyframe, its last frame (a keyframe of `two`) left out.
    const size_t far_from = clip.frames.size() * 2 / 3, far_to = clip.frames.size() - 1;
    const double psnr_one = meanPsnr(one, clip.frames, far_from, far_to);
    const double psnr_two = meanPsnr(two, clip.frames, far_from, far_to);
    const double own_first = psnrLuma(two.front(), gaussianBlur(clip.frames.front()));
    const double own_last = psnrLuma(two.back(), gaussianBlur(clip.frames.back()));

    const ReferenceFlow flow(clip.frames);
    const Flicker flicker_one = staticFlicker(clip.frames, one), flicker_two = staticFlicker(clip.frames, two);
    // f(B)'s own flicker, said beside them: a static camera's one-keyframe output holds the first
    // frame's painting and is stiller than the truth it is scored against.
    std::vector<cv::Mat> truth;
    for (const cv::Mat& frame : clip.frames) truth.push_back(gaussianBlur(frame));
    const Flicker flicker_truth = staticFlicker(clip.frames, truth);
    const double warp_one = flow.warpingError(one), warp_two = flow.warpingError(two);
    std::printf(
        "keyframes  far third vs f(B): one %.2f dB, two %.2f dB (%+.2f); own frames %.2f / %.2f dB; "
        "flicker %.3f / %.3f (f(B) itself %.3f); warp %.3f / %.3f\n",
        psnr_one, psnr_two, psnr_two - psnr_one, own_first, own_last, flicker_one.mean_change, flicker_two.mean_change,
        flicker_truth.mean_change, warp_one, warp_two);
    EXPECT_GE(psnr_two - psnr_one, 1.0);
    EXPECT_GE(own_first, 30.0);
    EXPECT_GE(own_last, 30.0);
    EXPECT_LE(warp_two, 1.2 * warp_one);
    if (flicker_one.static_pixels > 0) {
        EXPECT_LE(flicker_two.mean_change, 1.2 * flicker_one.mean_change);
    }
}

// A shot cut: each shot uses only the keyframes inside it. The first shot's frames come out bit for
// bit as they do with its keyframe alone, and the cut is said.
TEST(Keyframes, EachShotUsesOnlyTheKeyframesInsideIt) {
    SpooledClip demo = readDemo();
    SpooledClip clip;
    const int cut = 12;
    for (int t = 0; t < 24; ++t) {
        cv::Mat frame = demo.frames[t].clone();
        if (t >= cut) cv::flip(cv::Scalar::all(255) - frame, frame, -1);  // another scene: turned and negated
        clip.spool->put(t, frame);
        clip.frames.push_back(frame);
    }
    const std::vector<cv::Mat> alone = stylize(clip, {0}), both = stylize(clip, {0, cut + 4});
    for (int t = 0; t < 24; ++t) EXPECT_EQ(cuts[t], t == cut) << "frame " << t;
    for (int t = 0; t < cut; ++t) EXPECT_EQ(cv::norm(alone[t], both[t], cv::NORM_INF), 0.0) << "frame " << t;
    // The second shot is made from its own keyframe: backward to the cut, and its own frame as painted.
    EXPECT_GE(psnrLuma(both[cut + 4], gaussianBlur(clip.frames[cut + 4])), 30.0);
    EXPECT_GT(psnrLuma(both[cut], gaussianBlur(clip.frames[cut])),
              psnrLuma(alone[cut], gaussianBlur(clip.frames[cut])));
}

}  // namespace
}  // namespace analogies

// Shot cuts found in the frames: exactly at the joins of different clips, and none in a fast
// pan, a shaking camera or a light switched on.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "engine/shot_cuts.hpp"
#include "engine/temporal_synthesizer.hpp"
#include "eval/known_filters.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

const std::string kFaces = ANALOGIES_SOURCE_DIR "/tests/data/faces/";
const std::string kDemoClip = ANALOGIES_SOURCE_DIR "/recordings/demo.mp4";
const cv::Size kFrameSize(320, 240);

// A photo of tests/data enlarged `scale` times, for a camera to move over.
cv::Mat scene(const std::string& name, double scale) {
    const cv::Mat photo = cv::imread(kFaces + name, cv::IMREAD_COLOR);
    EXPECT_FALSE(photo.empty()) << name;
    cv::Mat large;
    cv::resize(photo, large, cv::Size(), scale, scale, cv::INTER_CUBIC);
    return large;
}

// A camera moving over `scene` by `step_px` each frame, right and down by half as much.
std::vector<cv::Mat> pan(const cv::Mat& scene, int frames, int step_px) {
    std::vector<cv::Mat> clip;
    for (int t = 0; t < frames; ++t)
        clip.push_back(scene(cv::Rect(cv::Point(t * step_px, t * step_px / 2), kFrameSize)).clone());
    return clip;
}

// A handheld camera over `scene`: each frame shifted by 0-6 px from a rest position.
std::vector<cv::Mat> shake(const cv::Mat& scene, int frames, int seed) {
    cv::RNG rng(seed);
    std::vector<cv::Mat> clip;
    for (int t = 0; t < frames; ++t)
        clip.push_back(
            scene(cv::Rect(cv::Point(20 + rng.uniform(-6, 7), 20 + rng.uniform(-6, 7)), kFrameSize)).clone());
    return clip;
}

std::vector<cv::Mat> demoClip(int frames) {
    std::vector<cv::Mat> clip;
    for (const cv::Mat& frame : test::decodeVideo(kDemoClip)) {
        if (static_cast<int>(clip.size()) == frames) break;
        cv::Mat scaled;
        cv::resize(frame, scaled, kFrameSize, 0, 0, cv::INTER_AREA);
        clip.push_back(scaled);
    }
    return clip;
}

// The frames where the detector finds a cut.
std::vector<int> cutsIn(const std::vector<cv::Mat>& clip) {
    ShotCutDetector detector;
    std::vector<int> cuts;
    for (size_t t = 0; t < clip.size(); ++t)
        if (detector.startsShot(clip[t])) cuts.push_back(static_cast<int>(t));
    return cuts;
}

std::vector<cv::Mat> joined(const std::vector<std::vector<cv::Mat>>& clips) {
    std::vector<cv::Mat> all;
    for (const auto& clip : clips) all.insert(all.end(), clip.begin(), clip.end());
    return all;
}

TEST(ShotCuts, FoundExactlyAtTheJoinsOfThreeClips) {
    const std::vector<cv::Mat> clip =
        joined({demoClip(14), pan(scene("astronaut.png", 2.0), 14, 12), shake(scene("new_wave_2.png", 1.5), 14, 1)});
    EXPECT_EQ(cutsIn(clip), (std::vector<int>{14, 28}));
}

TEST(ShotCuts, NoneInAFastPan) {
    for (int step_px : {8, 12, 16}) {
        SCOPED_TRACE(step_px);
        EXPECT_TRUE(cutsIn(pan(scene("astronaut.png", 2.5), 24, step_px)).empty());
        EXPECT_TRUE(cutsIn(pan(scene("bar55.png", 2.5), 24, step_px)).empty());
    }
}

TEST(ShotCuts, NoneInACameraShake) {
    for (int seed : {1, 2, 3}) {
        SCOPED_TRACE(seed);
        EXPECT_TRUE(cutsIn(shake(scene("new_wave_2.png", 1.5), 30, seed)).empty());
        EXPECT_TRUE(cutsIn(shake(scene("anne_helene.png", 2.0), 30, seed)).empty());
    }
}

// The same clip with a light switched on from frame 10: all of it 1.6 times as bright, or 60 grey
// levels brighter.
TEST(ShotCuts, NoneWhereALightIsSwitchedOn) {
    for (const auto& [gain, offset] : {std::pair{1.6, 0.0}, std::pair{1.0, 60.0}}) {
        SCOPED_TRACE(gain);
        for (std::vector<cv::Mat> clip : {demoClip(20), shake(scene("new_wave_2.png", 1.5), 20, 4)}) {
            for (size_t t = 10; t < clip.size(); ++t) clip[t].convertTo(clip[t], CV_8U, gain, offset);
            EXPECT_TRUE(cutsIn(clip).empty());
        }
    }
}

// Frames that are one flat colour have no structure to align (phase correlation answers half the
// frame's size there): a still grey or black clip is no cut at every frame.
TEST(ShotCuts, NoneInAFlatClip) {
    for (int grey : {0, 128}) {
        SCOPED_TRACE(grey);
        EXPECT_TRUE(cutsIn(std::vector<cv::Mat>(12, cv::Mat(kFrameSize, CV_8UC3, cv::Scalar::all(grey)))).empty());
    }
}

// The demo clip faded to black over `fade` frames, black for 5, and faded in again.
std::vector<cv::Mat> fadeThroughBlack(int fade) {
    const std::vector<cv::Mat> demo = demoClip(10 + 2 * fade);
    std::vector<cv::Mat> clip(demo.begin(), demo.begin() + 10);
    for (int t = 1; t <= fade; ++t) {
        cv::Mat faded;
        demo[9 + t].convertTo(faded, CV_8U, 1.0 - double(t) / fade);
        clip.push_back(faded);
    }
    clip.insert(clip.end(), 5, cv::Mat(kFrameSize, CV_8UC3, cv::Scalar::all(0)));
    for (int t = 1; t <= fade; ++t) {
        cv::Mat faded;
        demo[9 + fade + t].convertTo(faded, CV_8U, double(t) / fade);
        clip.push_back(faded);
    }
    return clip;
}

// A fade is no cut, and an all-black frame is no cut after another; a cut to black and back
// (a fade of one frame) is two.
TEST(ShotCuts, NoneInAFadeToBlackButACutToBlackIsOne) {
    for (int fade : {5, 10}) EXPECT_TRUE(cutsIn(fadeThroughBlack(fade)).empty()) << fade;
    EXPECT_EQ(cutsIn(fadeThroughBlack(1)), (std::vector<int>{10, 16}));
}

// A pan over one photo, a cut to another, and the pan after it: the cut frame is a first frame
// (the luminance remap fitted to the new shot), and the frame after it copies again.
TEST(TemporalSynthesizer, AShotCutStartsANewShotAndTheNextFrameCopiesAgain) {
    const cv::Size size(96, 72);
    const cv::Mat before = scene("astronaut.png", 0.5), after = scene("new_wave_2.png", 0.5);
    const cv::Mat a = before(cv::Rect(40, 40, 64, 48)).clone();
    const std::vector<cv::Mat> clip = {before(cv::Rect(0, 0, 96, 72)), before(cv::Rect(2, 1, 96, 72)),
                                       after(cv::Rect(0, 0, 96, 72)), after(cv::Rect(2, 1, 96, 72))};
    for (bool enabled : {true, false}) {
        SCOPED_TRACE(enabled);
        TemporalParams params;
        params.cuts.enabled = enabled;
        TemporalSynthesizer synthesizer(a, gaussianBlur(a), params);
        std::vector<FrameStats> stats;
        for (const cv::Mat& frame : clip) stats.push_back(synthesizer.process(frame.clone()).stats);
        EXPECT_TRUE(stats[0].first);
        EXPECT_FALSE(stats[0].cut) << "the first frame is no cut";
        EXPECT_FALSE(stats[1].first);
        EXPECT_EQ(stats[2].cut, enabled);
        EXPECT_EQ(stats[2].first, enabled);
        EXPECT_FALSE(stats[3].first);
        EXPECT_GT(stats[3].modePixels()[static_cast<int>(PixelMode::Copy)], 0);
        EXPECT_FALSE(stats[3].cut);
    }
}

TEST(TemporalSynthesizer, AResetByHandIsNoCut) {
    const cv::Mat photo = scene("astronaut.png", 0.5);
    const cv::Mat a = photo(cv::Rect(40, 40, 64, 48)).clone(), frame = photo(cv::Rect(0, 0, 96, 72)).clone();
    TemporalSynthesizer synthesizer(a, gaussianBlur(a), TemporalParams());
    synthesizer.process(frame);
    synthesizer.reset();
    const FrameStats stats = synthesizer.process(frame).stats;
    EXPECT_TRUE(stats.first);
    EXPECT_FALSE(stats.cut);
}

}  // namespace
}  // namespace analogies

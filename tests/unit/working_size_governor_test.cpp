// The live preview's working size that follows the machine (video/working_size_governor.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "video/working_size_governor.hpp"

namespace analogies {
namespace {

constexpr double kPeriod_ms = 1000.0 / 30;
constexpr int kFramesPerJudgement = WorkingSizeGovernor::kFramesSettling + WorkingSizeGovernor::kFramesJudged;

// Frames whose synthesis takes `ms_per_pixel` a pixel at the governor's size, until it settles
// or `frames` have run; the sizes it went through.
std::vector<cv::Size> run(WorkingSizeGovernor& governor, double ms_per_pixel, int frames) {
    std::vector<cv::Size> sizes{governor.size()};
    for (int i = 0; i < frames; ++i)
        if (governor.observe(ms_per_pixel * governor.size().area())) sizes.push_back(governor.size());
    return sizes;
}

TEST(WorkingSizeGovernor, AFastMachineClimbsToTheSourcesOwnSizeAndNoFurther) {
    WorkingSizeGovernor governor({640, 480}, 30, {320, 240});
    const std::vector<cv::Size> sizes = run(governor, 1e-6, 20 * kFramesPerJudgement);
    EXPECT_EQ(sizes.front(), cv::Size(320, 240));
    EXPECT_EQ(sizes.back(), cv::Size(640, 480));
    EXPECT_EQ(sizes.size(), 4u);  // 320, 400, 480, 640 on the long side, one step a judgement
    EXPECT_TRUE(governor.keepsRate());
}

TEST(WorkingSizeGovernor, ASlowMachineStepsDownToTheSmallestAndNoFurther) {
    WorkingSizeGovernor governor({1280, 960}, 30, {640, 480});
    const std::vector<cv::Size> sizes = run(governor, 1.0, 20 * kFramesPerJudgement);
    EXPECT_EQ(sizes.back(), cv::Size(240, 180)) << "the smallest that keeps a face readable";
    EXPECT_EQ(sizes.size(), 5u);  // 640, 480, 400, 320, 240 on the long side
    EXPECT_FALSE(governor.keepsRate());
}

TEST(WorkingSizeGovernor, SettlesOnTheLargestSizeThatKeepsTheRateAndStaysThere) {
    // 320x180 takes 70 % of the period: reached and kept; 400x226 takes 110 %, which it remembers.
    WorkingSizeGovernor governor({1280, 720}, 30, {640, 360});
    const double ms_per_pixel = 0.7 * kPeriod_ms / (320 * 180);
    run(governor, ms_per_pixel, 20 * kFramesPerJudgement);
    EXPECT_EQ(governor.size(), cv::Size(320, 180));
    EXPECT_EQ(run(governor, ms_per_pixel, 50 * kFramesPerJudgement).size(), 1u) << "no change once settled";
}

TEST(WorkingSizeGovernor, AStepFoundTooSlowIsNotTriedAgain) {
    // A cost that grows faster than the pixels: 400x300 looks fast enough from 320x240 (its
    // pixels alone predict 70 % of the period) but takes 100 %.
    WorkingSizeGovernor governor({640, 480}, 30, {320, 240});
    const auto cost_ms = [&](cv::Size s) { return 0.45 * kPeriod_ms * std::pow(s.area() / (320.0 * 240), 1.8); };
    std::vector<cv::Size> sizes{governor.size()};
    for (int i = 0; i < 30 * kFramesPerJudgement; ++i)
        if (governor.observe(cost_ms(governor.size()))) sizes.push_back(governor.size());
    EXPECT_EQ(sizes, (std::vector<cv::Size>{{320, 240}, {400, 300}, {320, 240}}));
}

TEST(WorkingSizeGovernor, TheFramesAfterAChangeAreNotJudged) {
    WorkingSizeGovernor governor({640, 480}, 30, {400, 300});
    // A new size's first frames are slow (a first frame searches everything): not a reason to go back.
    for (int i = 0; i < kFramesPerJudgement; ++i) governor.observe(2 * kPeriod_ms);
    ASSERT_EQ(governor.size(), cv::Size(320, 240));
    for (int i = 0; i < WorkingSizeGovernor::kFramesSettling; ++i) EXPECT_FALSE(governor.observe(10 * kPeriod_ms));
    for (int i = 0; i < WorkingSizeGovernor::kFramesJudged; ++i) governor.observe(0.5 * kPeriod_ms);
    EXPECT_EQ(governor.size(), cv::Size(320, 240));
}

TEST(WorkingSizeGovernor, ASourceSmallerThanTheLadderIsItsOwnOnlyStep) {
    WorkingSizeGovernor governor({200, 150}, 30, {320, 240});
    EXPECT_EQ(governor.size(), cv::Size(200, 150));
    EXPECT_EQ(run(governor, 1e-6, 5 * kFramesPerJudgement).size(), 1u);
}

}  // namespace
}  // namespace analogies

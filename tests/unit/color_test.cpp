#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "engine/color.hpp"

namespace analogies {
namespace {

TEST(Color, YiqRoundTripIsWithinOneLevel) {
    cv::Mat bgr(64, 64, CV_8UC3);
    cv::RNG rng(7);
    rng.fill(bgr, cv::RNG::UNIFORM, 0, 256);
    const cv::Mat back = yiqToBgr(bgrToYiq(bgr));
    cv::Mat diff;
    cv::absdiff(back, bgr, diff);
    double max_diff = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &max_diff);
    EXPECT_LE(max_diff, 1.0);
}

TEST(Color, GreyHasNoChrominanceAndItsValueAsLuminance) {
    const cv::Mat grey(4, 4, CV_8UC3, cv::Scalar(90, 90, 90));
    const cv::Mat yiq = bgrToYiq(grey);
    const cv::Vec3f v = yiq.at<cv::Vec3f>(1, 2);
    EXPECT_NEAR(v[0], 90.0f, 1e-3);
    EXPECT_NEAR(v[1], 0.0f, 1e-3);
    EXPECT_NEAR(v[2], 0.0f, 1e-3);
}

TEST(Color, RemapGivesTheTargetMeanAndDeviation) {
    cv::Mat y(50, 80, CV_32F);
    cv::RNG rng(3);
    rng.fill(y, cv::RNG::NORMAL, 100.0, 20.0);
    const LumaStats target{150.0, 5.0};
    const cv::Mat remapped = remapLuma(y, measureLuma(y), target);
    const LumaStats got = measureLuma(remapped);
    EXPECT_NEAR(got.mean, 150.0, 1e-3);
    EXPECT_NEAR(got.stddev, 5.0, 1e-3);
}

TEST(Color, RemapOfAFlatImageOnlyShiftsIt) {
    const cv::Mat flat(8, 8, CV_32F, cv::Scalar(40.0));
    const cv::Mat remapped = remapLuma(flat, measureLuma(flat), LumaStats{120.0, 30.0});
    EXPECT_FLOAT_EQ(remapped.at<float>(3, 3), 120.0f);
}

}  // namespace
}  // namespace analogies

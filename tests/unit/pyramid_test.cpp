#include <gtest/gtest.h>

#include "engine/pyramid.hpp"

namespace analogies {
namespace {

TEST(Pyramid, OddSizesRoundUp) {
    const cv::Mat image(241, 321, CV_32F, cv::Scalar(1));
    const Pyramid pyramid = gaussianPyramid(image, 4);
    ASSERT_EQ(pyramid.size(), 4u);
    EXPECT_EQ(pyramid[3].size(), cv::Size(321, 241));
    EXPECT_EQ(pyramid[2].size(), cv::Size(161, 121));
    EXPECT_EQ(pyramid[1].size(), cv::Size(81, 61));
    EXPECT_EQ(pyramid[0].size(), cv::Size(41, 31));
    for (int l = 1; l <= 4; ++l) EXPECT_EQ(levelSize({321, 241}, 4, l), pyramid[l - 1].size());
}

TEST(Pyramid, DefaultLevelsKeepTheCoarsestShortSideAtLeast24) {
    EXPECT_EQ(defaultLevels({320, 240}), 4);  // 240 120 60 30; 15 would be too small
    EXPECT_EQ(defaultLevels({640, 480}), 5);  // capped at 5
    EXPECT_EQ(defaultLevels({40, 30}), 1);
    EXPECT_EQ(defaultLevels({96, 48}), 2);
}

TEST(Pyramid, FitsLevelsNeedsEightPixelsAtTheCoarsest) {
    EXPECT_TRUE(fitsLevels({320, 240}, 5));   // 20x15
    EXPECT_FALSE(fitsLevels({64, 60}, 5));    // 4x4
    EXPECT_TRUE(fitsLevels({64, 60}, 4));     // 8x8
}

TEST(Pyramid, BlurKeepsAFlatImageFlat) {
    const cv::Mat image(30, 50, CV_32F, cv::Scalar(77));
    const Pyramid pyramid = gaussianPyramid(image, 3);
    double lo = 0, hi = 0;
    cv::minMaxLoc(pyramid[0], &lo, &hi);
    EXPECT_FLOAT_EQ(static_cast<float>(lo), 77.0f);
    EXPECT_FLOAT_EQ(static_cast<float>(hi), 77.0f);
}

}  // namespace
}  // namespace analogies

// The style measures on images whose answer is known.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "eval/style_quality.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

cv::Mat scene() {
    cv::Mat image(120, 160, CV_8UC3, cv::Scalar(90, 90, 90));
    cv::circle(image, {60, 60}, 30, cv::Scalar(220, 220, 220), -1);
    cv::rectangle(image, {100, 20}, {150, 100}, cv::Scalar(20, 20, 20), -1);
    return image;
}

TEST(StyleQuality, ContentIsOneForTheSceneAndMinusOneForItsNegative) {
    const cv::Mat b = scene();
    EXPECT_NEAR(blurredContent(b, b), 1.0, 1e-9);
    cv::Mat negative;
    cv::bitwise_not(b, negative);
    EXPECT_NEAR(blurredContent(b, negative), -1.0, 1e-6);
    const cv::Mat flat(b.size(), CV_8UC3, cv::Scalar(128, 128, 128));
    EXPECT_EQ(blurredContent(b, flat), 0.0);
}

TEST(StyleQuality, ContrastIsTheRatioOfDeviations) {
    const cv::Mat b = scene();
    cv::Mat washed;
    b.convertTo(washed, -1, 0.5, 64);
    EXPECT_NEAR(blurredContrast(b, washed), 0.5, 0.01);
    EXPECT_NEAR(blurredContrast(b, b), 1.0, 1e-9);
}

TEST(StyleQuality, TextureHistogramSeesGrain) {
    const TextureHistogram flat = textureHistogram(cv::Mat(50, 50, CV_8UC3, cv::Scalar(100, 100, 100)));
    EXPECT_DOUBLE_EQ(flat[0], 1.0);
    cv::Mat noise;
    cv::cvtColor(test::randomTexture({50, 50}, 3), noise, cv::COLOR_GRAY2BGR);
    const TextureHistogram grain = textureHistogram(noise);
    double sum = 0.0;
    for (double bin : grain) sum += bin;
    EXPECT_NEAR(sum, 1.0, 1e-9);
    EXPECT_LT(grain[0], 0.2);
    EXPECT_DOUBLE_EQ(chiSquare(grain, grain), 0.0);
    EXPECT_GT(chiSquare(grain, flat), 1.0);
}

// B has two halves labelled 0 and 255; A's left half is 0, its right half 255. A source map that
// sends the left half of B to A's left and the right half to A's left as well keeps only the left.
TEST(StyleQuality, OwnLabelShareCountsUnambiguousPixels) {
    LabelClasses classes;
    classes.thresholds = {128.0f};
    cv::Mat b_labels(20, 40, CV_8UC3, cv::Scalar(0, 0, 0));
    b_labels(cv::Rect(20, 0, 20, 20)).setTo(cv::Scalar(255, 255, 255));
    const cv::Mat a_labels = b_labels.clone();
    cv::Mat source_map(20, 40, CV_32SC2, cv::Scalar(5, 5));
    // Unambiguous: 5x5 neighbourhood of one label, so x in [0, 17] and [22, 39]: 18 + 18 columns.
    EXPECT_NEAR(ownLabelShare(b_labels, a_labels, source_map, classes), 0.5, 1e-9);
    for (int y = 0; y < 20; ++y)
        for (int x = 20; x < 40; ++x) source_map.at<cv::Vec2i>(y, x) = {30, 5};
    EXPECT_NEAR(ownLabelShare(b_labels, a_labels, source_map, classes), 1.0, 1e-9);
}

}  // namespace
}  // namespace analogies

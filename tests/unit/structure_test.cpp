// The structure mode's parts (engine/structure.hpp): the local tone and its inverse, and the
// share of kappa at edges (its style model: style_model_test.cpp).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "engine/color.hpp"
#include "engine/structure.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

cv::Mat ramp(cv::Size size) {
    cv::Mat y(size, CV_32F);
    for (int r = 0; r < y.rows; ++r)
        for (int c = 0; c < y.cols; ++c) y.at<float>(r, c) = 40.0f + 0.5f * c + 20.0f * ((r / 4 + c / 4) % 2);
    return y;
}

TEST(LocalTone, DoublesTheDetailCompressesTheLayoutAndInvertsExactly) {
    const cv::Mat y = ramp({160, 120});
    const LocalTone tone(y, cv::mean(y)[0], false);
    cv::Mat back = tone.invert(tone.toned());
    EXPECT_LT(cv::norm(back, y, cv::NORM_INF), 1e-3);
    // The checker (detail) gains, the ramp (layout) shrinks.
    cv::Mat detail_in, detail_out;
    cv::GaussianBlur(y, detail_in, cv::Size(), 8.0);
    cv::GaussianBlur(tone.toned(), detail_out, cv::Size(), 8.0);
    const double detail_gain = cv::norm(tone.toned() - detail_out) / cv::norm(y - detail_in);
    EXPECT_GT(detail_gain, 1.5);
    const double layout_in = y.at<float>(60, 150) - y.at<float>(60, 10);
    const double layout_out = detail_out.at<float>(60, 150) - detail_out.at<float>(60, 10);
    EXPECT_LT(std::abs(layout_out), 0.6 * std::abs(layout_in));
}

// The base is blurred at a quarter of 640x480 and brought back: the full 257-tap kernel's
// within a tenth of a grey level beyond two sigmas of the border, and 1.5 at the border.
TEST(LocalTone, TheBaseIsTheFullGaussiansWithinATenthInside) {
    for (const char* photo : {"stills/home.jpg", "stills/fruits.jpg"}) {
        const cv::Mat y = luminance(test::loadPhoto(photo, {640, 480}));
        const double mean = cv::mean(y)[0];
        const LocalTone tone(y, mean, false);
        // toned = kToneDetailGain y + (kToneBaseKept - kToneDetailGain) base + (1 - kToneBaseKept) mean
        using G = StructureGuide;
        const cv::Mat base = (tone.toned() - G::kToneDetailGain * y - (1.0 - G::kToneBaseKept) * mean) /
                             (G::kToneBaseKept - G::kToneDetailGain);
        cv::Mat full;
        cv::GaussianBlur(y, full, cv::Size(), G::kToneBaseScale * 640);
        const cv::Mat error = cv::abs(base - full);
        const cv::Rect inside(64, 64, 640 - 128, 480 - 128);
        EXPECT_LT(cv::norm(error(inside), cv::NORM_INF), 0.1) << photo;
        EXPECT_LT(cv::norm(error, cv::NORM_INF), 1.5) << photo;
    }
}

TEST(LocalTone, FlatSmoothsFaintGrainAndKeepsEdges) {
    // A step of 80 grey levels under grain of +-4: flat keeps the step's full gain and loses most
    // of the grain's; on raises both.
    cv::Mat y(120, 160, CV_32F), grain(y.size(), CV_32F);
    cv::randu(grain, -4.0f, 4.0f);
    for (int c = 0; c < y.cols; ++c) y.col(c).setTo(c < 80 ? 80.0f : 160.0f);
    y += grain;
    const double mean = cv::mean(y)[0];
    const LocalTone on(y, mean, false), flat(y, mean, true);
    auto grainOf = [](const cv::Mat& toned) {  // spread inside the left half, away from the step
        cv::Scalar m, sd;
        cv::meanStdDev(toned(cv::Rect(10, 10, 50, 100)), m, sd);
        return sd[0];
    };
    // Across the step's two pixels: a blur of the same reach as the filter would halve it.
    auto stepOf = [](const cv::Mat& toned) { return toned.at<float>(60, 80) - toned.at<float>(60, 79); };
    EXPECT_LT(grainOf(flat.toned()), 0.5 * grainOf(on.toned()));
    EXPECT_GT(stepOf(flat.toned()), 0.9 * stepOf(on.toned()));
    // Its inverse gives the smoothed luminance back (luminance colour mode shows it).
    const cv::Mat back = flat.invert(flat.toned());
    EXPECT_LT(grainOf(back), 0.5 * grainOf(y));
    EXPECT_NEAR(back.at<float>(60, 40), 80.0f, 4.0f);
}

TEST(KappaShare, IsWholeOnFlatGroundAndHalfAtTheEdgeScale) {
    cv::Mat share;
    kappaShare(cv::Mat(40, 40, CV_32F, cv::Scalar(100.0f)), share);
    EXPECT_NEAR(cv::norm(share - 1.0f, cv::NORM_INF), 0.0, 1e-6);
    cv::Mat slope(40, 40, CV_32F);
    for (int c = 0; c < slope.cols; ++c) slope.col(c).setTo(StructureGuide::kEdgeScale * c);
    kappaShare(slope, share);
    EXPECT_NEAR(share.at<float>(20, 20), 0.5f, 1e-4);  // a gradient of kEdgeScale grey levels a pixel
}

}  // namespace
}  // namespace analogies

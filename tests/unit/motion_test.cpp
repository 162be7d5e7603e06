#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "engine/motion.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

using test::randomTexture;

TEST(OneToOne, TheSmallestMoveKeepsAContestedPixel) {
    cv::Mat d(1, 6, CV_16SC2, cv::Scalar(0, 0));
    // Pixels 1 (move +2) and 4 (move -1) both choose pixel 3; pixel 3 itself moves away.
    d.at<cv::Vec2s>(0, 1) = {2, 0};
    d.at<cv::Vec2s>(0, 4) = {-1, 0};
    d.at<cv::Vec2s>(0, 3) = {2, 0};
    const cv::Mat prev = oneToOne(d);
    EXPECT_EQ(prev.at<int>(0, 4), 3);
    EXPECT_EQ(prev.at<int>(0, 1), -1);
    EXPECT_EQ(prev.at<int>(0, 0), 0);
    EXPECT_EQ(prev.at<int>(0, 3), -1);  // pixel 5 stays and keeps itself
}

TEST(OneToOne, EqualMovesGoToTheFirstInScanOrder) {
    cv::Mat d(1, 5, CV_16SC2, cv::Scalar(0, 0));
    d.at<cv::Vec2s>(0, 1) = {1, 0};   // -> 2
    d.at<cv::Vec2s>(0, 3) = {-1, 0};  // -> 2, same |d|
    d.at<cv::Vec2s>(0, 2) = {2, 0};   // 2 itself leaves for 4, and 4 stays: 4 keeps 4
    const cv::Mat prev = oneToOne(d);
    EXPECT_EQ(prev.at<int>(0, 1), 2);
    EXPECT_EQ(prev.at<int>(0, 3), -1);
    EXPECT_EQ(prev.at<int>(0, 4), 4);
    EXPECT_EQ(prev.at<int>(0, 2), -1);
}

TEST(Motion, FindsAPureTranslation) {
    const cv::Mat previous = randomTexture({64, 48}, 1);
    cv::Mat current(previous.size(), CV_8U, cv::Scalar(0));
    previous(cv::Rect(0, 0, 61, 46)).copyTo(current(cv::Rect(3, 2, 61, 46)));  // content moves by (3, 2)
    const MotionField m = estimateMotion(current, previous, 5, 0.16f);
    // Every pixel finds (-3, -2). The uncovered strip's pixels match somewhere at random and, by
    // the one-to-one rule, may take a u from a pixel with a longer move within reach of them
    // (3n = 15 px, claiming a u up to 15 px off): beyond that, every pixel keeps its true one.
    for (int y = 4; y < 46; ++y)
        for (int x = 5; x < 62; ++x) ASSERT_EQ(m.displacement.at<cv::Vec2s>(y, x), cv::Vec2s(-3, -2)) << x << "," << y;
    for (int y = 2 + 15 + 2; y < 46; ++y)
        for (int x = 3 + 15 + 3; x < 62; ++x) {
            ASSERT_EQ(m.prev.at<int>(y, x), (y - 2) * 64 + (x - 3)) << x << "," << y;
        }
}

TEST(Motion, StillAndFlatRegionsMapToThemselves) {
    const cv::Mat flat(40, 40, CV_8U, cv::Scalar(128));
    const MotionField m = estimateMotion(flat, flat, 5, 0.0f);  // every displacement ties
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) ASSERT_EQ(m.prev.at<int>(y, x), y * 40 + x);
}

TEST(Motion, TheWindowIsSixNPlusOneWide) {
    const cv::Mat previous = randomTexture({120, 60}, 2);
    cv::Mat current(previous.size(), CV_8U);
    // A move of 15 (= 3n for n = 5) is found; one of 16 is out of reach.
    for (int shift : {15, 16}) {
        current.setTo(0);
        previous(cv::Rect(0, 0, 120 - shift, 60)).copyTo(current(cv::Rect(shift, 0, 120 - shift, 60)));
        const MotionField m = estimateMotion(current, previous, 5, 0.0f);
        const cv::Vec2s d = m.displacement.at<cv::Vec2s>(30, 80);
        EXPECT_EQ(d == cv::Vec2s(static_cast<short>(-shift), 0), shift == 15) << "shift " << shift;
    }
}

}  // namespace
}  // namespace analogies

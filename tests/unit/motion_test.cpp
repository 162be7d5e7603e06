#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/motion.hpp"
#include "engine/workers.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

using test::randomTexture;

// Grain blurred enough to keep its texture three pyramid levels down.
cv::Mat grain(cv::Size size, int seed) {
    cv::Mat m = randomTexture(size, seed);
    cv::GaussianBlur(m, m, cv::Size(), 1.5);
    cv::normalize(m, m, 0, 255, cv::NORM_MINMAX);
    return m;
}

// `previous` moved by (dx, dy): the motion u - p of every pixel is (-dx, -dy).
cv::Mat moved(const cv::Mat& previous, int dx, int dy) {
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
    cv::Mat current;
    cv::warpAffine(previous, current, shift, previous.size(), cv::INTER_NEAREST, cv::BORDER_REFLECT);
    return current;
}

// The coarse-to-fine field of a three-level pyramid, through each level as the synthesizer does.
MotionField coarseToFine(const cv::Mat& current, const cv::Mat& previous, float smoothness) {
    return MotionEstimator(5, smoothness, MotionSearch::CoarseToFine).estimatePyramid(current, previous, 3);
}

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

TEST(CoarseToFine, FindsAShiftFarBeyondItsReachAroundZero) {
    const cv::Mat previous = grain({200, 150}, 3);
    const cv::Mat current = moved(previous, 11, -7);
    const MotionField m = coarseToFine(current, previous, 0.16f);
    // The finest level tries zero +-1 and the coarser level's choices: (-11, 7) only through them.
    for (int y = 20; y < 130; ++y)
        for (int x = 20; x < 180; ++x) ASSERT_EQ(m.displacement.at<cv::Vec2s>(y, x), cv::Vec2s(-11, 7)) << x << "," << y;
}

TEST(CoarseToFine, AgreesWithTheFullWindowWhereTheMotionIsInReach) {
    // A textured square moves by (6, 3) over a still textured background.
    const cv::Mat previous = grain({160, 120}, 4);
    cv::Mat current = previous.clone();
    const cv::Mat square = grain({40, 40}, 5);
    square.copyTo(previous(cv::Rect(50, 40, 40, 40)));
    square.copyTo(current(cv::Rect(56, 43, 40, 40)));
    const MotionField full = estimateMotion(current, previous, 5, 0.16f);
    const MotionField c2f = coarseToFine(current, previous, 0.16f);
    // Away from the square's edges and the background it uncovers (which matches at random): off
    // both squares by more than n / 2, or inside the moved one by more.
    const cv::Rect both(50 - 3, 40 - 3, 46 + 6, 43 + 6), inside(56 + 3, 43 + 3, 40 - 6, 40 - 6);
    for (int y = 0; y < current.rows; ++y)
        for (int x = 0; x < current.cols; ++x) {
            if (both.contains({x, y}) && !inside.contains({x, y})) continue;
            ASSERT_EQ(c2f.displacement.at<cv::Vec2s>(y, x), full.displacement.at<cv::Vec2s>(y, x)) << x << "," << y;
        }
    EXPECT_EQ(c2f.displacement.at<cv::Vec2s>(63, 76), cv::Vec2s(-6, -3));
    EXPECT_EQ(c2f.displacement.at<cv::Vec2s>(10, 10), cv::Vec2s(0, 0));
}

TEST(CoarseToFine, FlatRegionsMapToThemselvesWhateverTheCoarserMotion) {
    const cv::Mat flat(40, 40, CV_8U, cv::Scalar(128));
    const cv::Mat coarser(20, 20, CV_16SC2, cv::Scalar(4, -3));  // every candidate ties: zero is the smallest
    const MotionField m = estimateMotion(flat, flat, 5, 0.0f, coarser);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) ASSERT_EQ(m.prev.at<int>(y, x), y * 40 + x);
}

TEST(CoarseToFine, TheWindowStillBoundsTheMotion) {
    // The coarser level's 8 doubled is 16, one more than the window's 15: out of reach as in the full search.
    const cv::Mat previous = grain({120, 60}, 2);
    const cv::Mat coarser(30, 60, CV_16SC2, cv::Scalar(-8, 0));
    const MotionField m = estimateMotion(moved(previous, 16, 0), previous, 5, 0.0f, coarser);
    EXPECT_NE(m.displacement.at<cv::Vec2s>(30, 80), cv::Vec2s(-16, 0));
    EXPECT_LE(std::abs(m.displacement.at<cv::Vec2s>(30, 80)[0]), 15);
}

TEST(CoarseToFine, IdenticalAcrossThreadCounts) {
    const cv::Mat previous = grain({200, 150}, 6);
    const cv::Mat current = moved(previous, 5, 2);
    MotionField fields[3];
    for (int threads : {1, 2, 3}) {
        Workers workers(threads);
        const WorkersInUse use(workers);
        fields[threads - 1] = coarseToFine(current, previous, 0.16f);
    }
    for (int t = 1; t < 3; ++t) {
        EXPECT_EQ(cv::norm(fields[0].displacement, fields[t].displacement, cv::NORM_INF), 0.0) << t + 1 << " threads";
        EXPECT_EQ(cv::norm(fields[0].prev, fields[t].prev, cv::NORM_INF), 0.0) << t + 1 << " threads";
    }
}

}  // namespace
}  // namespace analogies

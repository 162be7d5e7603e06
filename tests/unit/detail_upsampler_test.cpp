// B' above the working size with A''s own detail (engine/detail_upsampler.hpp).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "engine/color.hpp"
#include "engine/detail_upsampler.hpp"
#include "engine/workers.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

const cv::Size kFull(240, 180), kWorking(120, 90);

// A' with detail finer than its working size keeps: a photo, sharpened grain over it.
cv::Mat paintingAtFullSize() {
    cv::Mat photo = test::loadPhoto("stills/fruits.jpg", kFull), grain;
    cv::merge(std::vector<cv::Mat>{test::randomTexture(kFull, 1), test::randomTexture(kFull, 2),
                                   test::randomTexture(kFull, 3)},
              grain);
    cv::addWeighted(photo, 0.7, grain, 0.3, 0.0, photo);
    return photo;
}

cv::Mat atWorkingSize(const cv::Mat& image) {
    cv::Mat small;
    cv::resize(image, small, kWorking, 0, 0, cv::INTER_AREA);
    return small;
}

// s(q) = q + shift: B' is A' at the working size, moved by `shift` (copied whole: coherent).
cv::Mat shiftedMap(cv::Size size, cv::Point shift) {
    cv::Mat map(size, CV_32SC2);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) map.at<cv::Vec2i>(y, x) = {x + shift.x, y + shift.y};
    return map;
}

// B' at `size`, with the detail of A' at kWorking.
cv::Mat upsample(const cv::Mat& a_prime, const cv::Mat& b_prime, const cv::Mat& map, cv::Size size, float gain) {
    return upsampleWithDetail(b_prime, map, PaintingDetail(a_prime, kWorking), size, gain);
}

cv::Mat plainUpscale(const cv::Mat& image, cv::Size size) {
    cv::Mat up;
    cv::resize(image, up, size, 0, 0, cv::INTER_LINEAR);
    return up;
}

TEST(UpsampleWithDetail, ACoherentMatchGivesThePaintingAtItsOwnResolution) {
    const cv::Mat a_prime = paintingAtFullSize();
    const cv::Mat b_prime = atWorkingSize(a_prime);
    const cv::Mat out = upsample(a_prime, b_prime, shiftedMap(kWorking, {0, 0}), kFull, 0.0f);
    ASSERT_EQ(out.size(), kFull);
    const double detail_db = cv::PSNR(out, a_prime), plain_db = cv::PSNR(plainUpscale(b_prime, kFull), a_prime);
    std::printf("A' itself: %.1f dB with its detail, %.1f dB upscaled\n", detail_db, plain_db);
    EXPECT_GT(detail_db, 40.0);
    EXPECT_GT(detail_db, plain_db + 10.0);
}

TEST(UpsampleWithDetail, AMovedPatchReadsTheDetailWhereItsMatchesPoint) {
    // B' is the part of A' 10 working pixels right and 6 down: its detail is that part's.
    const cv::Mat a_prime = paintingAtFullSize();
    const cv::Mat working = atWorkingSize(a_prime);
    const cv::Rect part(10, 6, 100, 80);
    const cv::Mat out = upsample(a_prime, working(part).clone(), shiftedMap(part.size(), {10, 6}), {200, 160}, 0.0f);
    const cv::Mat expected = a_prime(cv::Rect(20, 12, 200, 160));
    // Inside a pixel of the border, where the moved map reads A' past the part.
    const cv::Rect inner(2, 2, 196, 156);
    EXPECT_GT(cv::PSNR(out(inner), expected(inner)), 40.0);
}

TEST(UpsampleWithDetail, TheBordersAreReadLikeTheInside) {
    // Ten times the working size: a border read at one place would smear five pixels of it.
    const cv::Mat a_prime = paintingAtFullSize();
    const cv::Size working(24, 18);
    cv::Mat b_prime;
    cv::resize(a_prime, b_prime, working, 0, 0, cv::INTER_AREA);
    const cv::Mat out =
        upsampleWithDetail(b_prime, shiftedMap(working, {0, 0}), PaintingDetail(a_prime, working), kFull, 0.0f);
    const cv::Rect left(0, 0, 6, kFull.height), top(0, 0, kFull.width, 6);
    const cv::Rect right(kFull.width - 6, 0, 6, kFull.height), bottom(0, kFull.height - 6, kFull.width, 6);
    for (const cv::Rect& border : {left, top, right, bottom})
        EXPECT_GT(cv::PSNR(out(border), a_prime(border)), 35.0) << border;
}

TEST(UpsampleWithDetail, InLuminanceModeOnlyTheLuminanceGainsDetail) {
    const cv::Mat a_prime = paintingAtFullSize();
    const cv::Mat b_prime = atWorkingSize(test::loadPhoto("stills/home.jpg", kFull));
    const cv::Mat out = upsample(a_prime, b_prime, shiftedMap(kWorking, {0, 0}), kFull, 0.5f);
    const cv::Mat plain = plainUpscale(b_prime, kFull);
    std::vector<cv::Mat> out_yiq, plain_yiq;
    cv::split(bgrToYiq(out), out_yiq);
    cv::split(bgrToYiq(plain), plain_yiq);
    // I and Q as the plain upscale's (B''s colours), within rounding where nothing clips.
    for (int c = 1; c < 3; ++c) EXPECT_LT(cv::mean(cv::abs(out_yiq[c] - plain_yiq[c]))[0], 0.5) << c;
    // Y: the plain upscale plus half of A''s luminance detail.
    cv::Mat a_y, a_y_back;
    cv::cvtColor(a_prime, a_y, cv::COLOR_BGR2GRAY);
    a_y.convertTo(a_y, CV_32F);
    cv::resize(atWorkingSize(a_y), a_y_back, kFull, 0, 0, cv::INTER_LINEAR);
    const cv::Mat added = out_yiq[0] - plain_yiq[0], detail = a_y - a_y_back;
    EXPECT_LT(cv::mean(cv::abs(added - 0.5 * detail))[0], 1.0);
    EXPECT_GT(cv::mean(cv::abs(added))[0], 2.0);
}

TEST(UpsampleWithDetail, TheWorkingSizeIsBPrimeItselfAndASmallerOutputIsScaledDown) {
    const cv::Mat a_prime = paintingAtFullSize();
    const cv::Mat b_prime = atWorkingSize(a_prime);
    const cv::Mat map = shiftedMap(kWorking, {0, 0});
    EXPECT_EQ(cv::norm(upsample(a_prime, b_prime, map, kWorking, 0.0f), b_prime, cv::NORM_INF), 0.0);
    cv::Mat half;
    cv::resize(b_prime, half, {60, 45}, 0, 0, cv::INTER_AREA);
    EXPECT_EQ(cv::norm(upsample(a_prime, b_prime, map, {60, 45}, 0.0f), half, cv::NORM_INF), 0.0);
}

TEST(UpsampleWithDetail, ThreadCountDoesNotChangeTheOutput) {
    const cv::Mat a_prime = paintingAtFullSize();
    // Matches of every kind: coherent runs broken every few pixels.
    cv::Mat map(kWorking, CV_32SC2);
    cv::RNG rng(4);
    for (int y = 0; y < kWorking.height; ++y)
        for (int x = 0; x < kWorking.width; ++x)
            map.at<cv::Vec2i>(y, x) = x % 5
                                          ? cv::Vec2i(std::min(x + 3, kWorking.width - 1), y)
                                          : cv::Vec2i(rng.uniform(0, kWorking.width), rng.uniform(0, kWorking.height));
    const cv::Mat b_prime = atWorkingSize(a_prime);
    cv::Mat first;
    for (int threads : {4, 2, 1}) {
        Workers workers(threads);
        const WorkersInUse use(workers);
        const cv::Mat out = upsample(a_prime, b_prime, map, {360, 270}, 0.0f);
        if (first.empty())
            first = out;
        else
            EXPECT_EQ(cv::norm(out, first, cv::NORM_INF), 0.0) << threads << " threads";
    }
}

}  // namespace
}  // namespace analogies

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "engine/image_analogy.hpp"
#include "eval/known_filters.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

AnalogyResult run(int threads) {
    const int before = cv::getNumThreads();
    cv::setNumThreads(threads);
    const cv::Mat a = test::loadPhoto("stills/fruits.jpg", {160, 120});
    const cv::Mat b = test::loadPhoto("stills/home.jpg", {160, 120});
    AnalogyParams params;
    AnalogyResult result = synthesizeImage(a, emboss(a), b, params);
    cv::setNumThreads(before);
    return result;
}

bool identical(const cv::Mat& x, const cv::Mat& y) {
    return x.size() == y.size() && x.type() == y.type() && cv::norm(x, y, cv::NORM_INF) == 0.0;
}

TEST(Determinism, TwoRunsGiveTheSameBits) {
    REQUIRE_SHARED_DATA();
    const AnalogyResult first = run(2), second = run(2);
    EXPECT_TRUE(identical(first.output, second.output));
    EXPECT_TRUE(identical(first.source_map, second.source_map));
}

TEST(Determinism, ThreadCountDoesNotChangeTheOutput) {
    REQUIRE_SHARED_DATA();
    const AnalogyResult one = run(1), two = run(2), four = run(4);
    EXPECT_TRUE(identical(one.output, two.output));
    EXPECT_TRUE(identical(one.output, four.output));
    EXPECT_TRUE(identical(one.source_map, four.source_map));
}

}  // namespace
}  // namespace analogies

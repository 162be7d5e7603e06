#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "engine/image_analogy.hpp"
#include "eval/known_filters.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

struct Pair {
    std::string name;
    cv::Mat a, b;
};

// Shapes over blurred grain; and, where ../shared/data is, two photos.
std::vector<Pair> pairs() {
    auto scene = [](int seed) {
        cv::Mat m(120, 160, CV_8UC3);
        cv::RNG rng(seed);
        rng.fill(m, cv::RNG::UNIFORM, 0, 256);
        cv::GaussianBlur(m, m, cv::Size(), 1.5);
        for (int i = 0; i < 10; ++i)
            cv::rectangle(m, cv::Rect(rng.uniform(0, 140), rng.uniform(0, 100), 20, 16),
                          cv::Scalar(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256)), -1);
        return m;
    };
    std::vector<Pair> all = {{"synthetic", scene(1), scene(2)}};
    if (test::haveData())
        all.push_back({"photos", test::loadPhoto("stills/fruits.jpg", {160, 120}), test::loadPhoto("stills/home.jpg", {160, 120})});
    return all;
}

AnalogyResult run(int threads, const Pair& pair) {
    const int before = cv::getNumThreads();
    cv::setNumThreads(threads);
    AnalogyParams params;
    AnalogyResult result = synthesizeImage(pair.a, emboss(pair.a), pair.b, params);
    cv::setNumThreads(before);
    return result;
}

bool identical(const cv::Mat& x, const cv::Mat& y) {
    return x.size() == y.size() && x.type() == y.type() && cv::norm(x, y, cv::NORM_INF) == 0.0;
}

TEST(Determinism, TwoRunsGiveTheSameBits) {
    for (const Pair& pair : pairs()) {
        SCOPED_TRACE(pair.name);
        const AnalogyResult first = run(2, pair), second = run(2, pair);
        EXPECT_TRUE(identical(first.output, second.output));
        EXPECT_TRUE(identical(first.source_map, second.source_map));
    }
}

TEST(Determinism, ThreadCountDoesNotChangeTheOutput) {
    for (const Pair& pair : pairs()) {
        SCOPED_TRACE(pair.name);
        // Most threads first: once OpenCV's TBB pool has been held to one worker, it ignores
        // later requests for more (TBB says so once on stderr).
        const AnalogyResult four = run(4, pair), two = run(2, pair), one = run(1, pair);
        EXPECT_TRUE(identical(one.output, two.output));
        EXPECT_TRUE(identical(one.output, four.output));
        EXPECT_TRUE(identical(one.source_map, four.source_map));
    }
}

}  // namespace
}  // namespace analogies

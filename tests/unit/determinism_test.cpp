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

// Shapes over blurred grain, and two photos.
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
    return {
        {"synthetic", scene(1), scene(2)},
        {"photos", test::loadPhoto("stills/fruits.jpg", {160, 120}), test::loadPhoto("stills/home.jpg", {160, 120})}};
}

AnalogyResult run(int threads, const Pair& pair, StructureMode structure = StructureMode::Off) {
    AnalogyParams params;
    params.structure = structure;
    params.threads = threads;
    return synthesizeImage(pair.a, emboss(pair.a), pair.b, params);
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
    // Most threads first: once OpenCV's TBB pool has been held to one worker, it ignores later
    // requests for more (TBB says so once on stderr). Every method: the paper's, and with B's
    // structure carried (its local tone, gradients and weights), flat (a bilateral filter) too.
    const StructureMode modes[] = {StructureMode::Off, StructureMode::On, StructureMode::Flat};
    std::vector<AnalogyResult> by_threads[3];
    for (int threads : {4, 2, 1})
        for (const Pair& pair : pairs())
            for (int m = 0; m < 3; ++m) by_threads[m].push_back(run(threads, pair, modes[m]));
    for (const auto& results : by_threads) {
        const size_t n = results.size() / 3;  // per thread count: one result per pair
        for (size_t i = 0; i < n; ++i) {
            EXPECT_TRUE(identical(results[2 * n + i].output, results[n + i].output)) << "pair " << i;
            EXPECT_TRUE(identical(results[2 * n + i].output, results[i].output)) << "pair " << i;
            EXPECT_TRUE(identical(results[2 * n + i].source_map, results[i].source_map)) << "pair " << i;
        }
    }
    EXPECT_FALSE(identical(by_threads[0].front().output, by_threads[1].front().output))
        << "carrying structure must change the result";
    EXPECT_FALSE(identical(by_threads[1].back().output, by_threads[2].back().output))
        << "flat must smooth the photo's faint texture";
}

}  // namespace
}  // namespace analogies

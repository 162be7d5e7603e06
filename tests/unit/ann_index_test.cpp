#include <gtest/gtest.h>

#include <cstdio>

#include "engine/ann_index.hpp"
#include "engine/style_model.hpp"
#include "support/known_filters.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

struct Nearest {
    int index;
    float distance;
};

Nearest bruteForce(const cv::Mat& points, const float* query) {
    Nearest best{-1, std::numeric_limits<float>::max()};
    for (int i = 0; i < points.rows; ++i) {
        const float d = squaredDistance(query, points.ptr<float>(i), points.cols);
        if (d < best.distance) best = {i, d};
    }
    return best;
}

// The finest level's PCA-projected source vectors of a real photo pair.
cv::Mat realPoints(cv::Mat& queries) {
    const cv::Mat a = test::loadPhoto("stills/fruits.jpg", {160, 120});
    const cv::Mat b = test::loadPhoto("stills/baboon.jpg", {160, 120});
    AnalogyParams params;
    const StyleModel model(a, test::gaussianBlur(a), b.size(), LumaStats{120.0, 50.0}, params);
    const SourceLevel& level = model.finest();
    // Queries: source vectors of a different image, as the synthesis would ask.
    const StyleModel other(b, test::gaussianBlur(b), b.size(), LumaStats{120.0, 50.0}, params);
    queries = level.pca.projectRows(other.finest().features);
    return level.pca.projectRows(level.features);
}

TEST(AnnIndex, ExactSearchAgreesWithBruteForce) {
    REQUIRE_SHARED_DATA();
    cv::Mat queries;
    const cv::Mat points = realPoints(queries);
    const AnnIndex index(points, 0.0f);
    ASSERT_EQ(index.size(), points.rows);
    for (int q = 0; q < queries.rows; q += 97) {
        const float* query = queries.ptr<float>(q);
        const Nearest truth = bruteForce(points, query);
        const int got = index.nearest(query);
        EXPECT_FLOAT_EQ(squaredDistance(query, points.ptr<float>(got), points.cols), truth.distance) << "query " << q;
    }
}

TEST(AnnIndex, ApproximateSearchStaysWithinItsBound) {
    REQUIRE_SHARED_DATA();
    cv::Mat queries;
    const cv::Mat points = realPoints(queries);
    const float eps = AnalogyParams().ann_eps;
    const AnnIndex index(points, eps);
    int exact = 0, total = 0;
    for (int q = 0; q < queries.rows; q += 53, ++total) {
        const float* query = queries.ptr<float>(q);
        const Nearest truth = bruteForce(points, query);
        const float got = squaredDistance(query, points.ptr<float>(index.nearest(query)), points.cols);
        EXPECT_LE(got, (1.0f + eps) * truth.distance * 1.0001f + 1e-4f);
        exact += got <= truth.distance;
    }
    const double recall = static_cast<double>(exact) / total;
    std::printf("ANN recall@1 at eps %.1f: %.4f over %d queries of %d points\n", eps, recall, total, points.rows);
    EXPECT_GE(recall, 0.8);
}

}  // namespace
}  // namespace analogies

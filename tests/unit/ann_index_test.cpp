#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <flann/flann.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "engine/ann_index.hpp"
#include "engine/style_model.hpp"
#include "eval/known_filters.hpp"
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

// The finest level's PCA-projected source vectors of an image pair, and queries from another
// image, as the synthesis would ask.
struct PointSet {
    std::string name;
    cv::Mat points, queries;
};

PointSet pointSet(const std::string& name, const cv::Mat& a, const cv::Mat& b) {
    AnalogyParams params;
    StyleModel model(a, gaussianBlur(a), b.size(), params), other(b, gaussianBlur(b), b.size(), params);
    model.indexAllLevels();
    other.indexAllLevels();
    const SourceLevel& level = model.finest();
    return {name, level.pca.projectRows(level.layout.gatherAll(level.planes)),
            level.pca.projectRows(other.finest().layout.gatherAll(other.finest().planes))};
}

// Flat regions (which FLANN splits unevenly: the tree's riskiest shape), a gradient and grain.
cv::Mat syntheticScene(int seed) {
    cv::Mat scene(120, 160, CV_8UC3);
    for (int y = 0; y < scene.rows; ++y)
        for (int x = 0; x < scene.cols; ++x)
            scene.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(x), static_cast<uchar>(y * 2), 90);
    cv::RNG rng(seed);
    for (int i = 0; i < 12; ++i)
        cv::circle(scene, {rng.uniform(0, 160), rng.uniform(0, 120)}, rng.uniform(5, 30),
                   cv::Scalar(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256)), -1);
    cv::Mat grain(40, 50, CV_8UC3);
    rng.fill(grain, cv::RNG::UNIFORM, 0, 256);
    grain.copyTo(scene(cv::Rect(100, 70, 50, 40)));
    return scene;
}

// A synthetic pair and a real photo pair.
std::vector<PointSet> pointSets() {
    return {pointSet("synthetic", syntheticScene(1), syntheticScene(2)),
            pointSet("photos", test::loadPhoto("stills/fruits.jpg", {160, 120}),
                     test::loadPhoto("stills/baboon.jpg", {160, 120}))};
}

TEST(AnnIndex, ExactSearchAgreesWithBruteForce) {
    for (const PointSet& set : pointSets()) {
        SCOPED_TRACE(set.name);
        const cv::Mat &points = set.points, &queries = set.queries;
        const AnnIndex index(points, 0.0f);
        ASSERT_EQ(index.size(), points.rows);
        for (int q = 0; q < queries.rows; q += 97) {
            const float* query = queries.ptr<float>(q);
            const Nearest truth = bruteForce(points, query);
            const int got = index.nearest(query);
            EXPECT_FLOAT_EQ(squaredDistance(query, points.ptr<float>(got), points.cols), truth.distance)
                << "query " << q;
        }
    }
}

TEST(AnnIndex, ApproximateSearchStaysWithinItsBound) {
    for (const PointSet& set : pointSets()) {
        SCOPED_TRACE(set.name);
        const cv::Mat &points = set.points, &queries = set.queries;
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
}

// The tree view's walk is FLANN's own: at the default eps every query finds a point exactly as
// near as FLANN's findNeighbors finds (ties may name another point at that distance).
TEST(AnnIndex, WholeTreeSearchAnswersAsFlannDoes) {
    for (const PointSet& set : pointSets()) {
        SCOPED_TRACE(set.name);
        cv::Mat points = set.points, queries = set.queries;  // FLANN takes non-const rows
        const float eps = AnalogyParams().ann_eps;
        const AnnIndex index(points, eps);
        flann::KDTreeSingleIndex<flann::L2<float>> flann_index(
            flann::Matrix<float>(points.ptr<float>(), points.rows, points.cols),
            flann::KDTreeSingleIndexParams(AnnIndex::kLeafSize));
        flann_index.buildIndex();
        flann::SearchParams search;
        search.eps = eps;
        int checked = 0;
        for (int q = 0; q < queries.rows; q += 7, ++checked) {
            float* query = queries.ptr<float>(q);
            int flann_row = -1;
            float flann_distance = 0.0f;
            flann::Matrix<int> rows(&flann_row, 1, 1);
            flann::Matrix<float> distances(&flann_distance, 1, 1);
            flann_index.knnSearch(flann::Matrix<float>(query, 1, points.cols), rows, distances, 1, search);
            const int ours = index.nearest(query);
            ASSERT_GE(ours, 0);
            EXPECT_EQ(squaredDistance(query, points.ptr<float>(ours), points.cols),
                      squaredDistance(query, points.ptr<float>(flann_row), points.cols))
                << "query " << q;
        }
        EXPECT_GT(checked, 2000);
    }
}

// A limit on the leaves a query reads trades recall for work: the tighter the limit, the fewer
// exact answers; a limit no query reaches changes nothing.
TEST(AnnIndex, ALeafLimitTradesRecallForWork) {
    for (const PointSet& set : pointSets()) {
        SCOPED_TRACE(set.name);
        const cv::Mat &points = set.points, &queries = set.queries;
        const AnnIndex exact(points, 0.0f);
        auto recall = [&](const AnnIndex& index) {
            int same = 0, total = 0;
            for (int q = 0; q < queries.rows; q += 31, ++total) {
                const float* query = queries.ptr<float>(q);
                same += squaredDistance(query, points.ptr<float>(index.nearest(query)), points.cols) <=
                        squaredDistance(query, points.ptr<float>(exact.nearest(query)), points.cols);
            }
            return static_cast<double>(same) / total;
        };
        const double one = recall(AnnIndex(points, 0.0f, 1)), eight = recall(AnnIndex(points, 0.0f, 8)),
                     many = recall(AnnIndex(points, 0.0f, 64)), all = recall(AnnIndex(points, 0.0f, points.rows));
        std::printf("recall@1 at eps 0 reading at most 1 / 8 / 64 / all leaves: %.3f / %.3f / %.3f / %.3f\n", one,
                    eight, many, all);
        EXPECT_LT(one, eight);
        EXPECT_LT(eight, many);
        EXPECT_EQ(all, 1.0);
    }
}

TEST(AnnIndex, SubtreeSearchReturnsTheTrueBestOfItsSubtree) {
    for (const PointSet& set : pointSets()) {
        SCOPED_TRACE(set.name);
        const cv::Mat &points = set.points, &queries = set.queries;
        const AnnIndex index(points, 0.0f);
        int checked = 0;
        for (const int min_size : {40, 300, 2000, 8000}) {
            for (int q = 0; q < queries.rows; q += 211) {
                const int around = (q * 7919) % points.rows;
                const std::vector<int> members = index.subtreeMembers(around, min_size);
                ASSERT_GE(static_cast<int>(members.size()), min_size);
                ASSERT_NE(std::find(members.begin(), members.end(), around), members.end());
                const float* query = queries.ptr<float>(q);
                float best = std::numeric_limits<float>::max();
                for (int m : members) best = std::min(best, squaredDistance(query, points.ptr<float>(m), points.cols));
                const int got = index.nearestInSubtree(query, around, min_size);
                ASSERT_NE(std::find(members.begin(), members.end(), got), members.end());
                EXPECT_FLOAT_EQ(squaredDistance(query, points.ptr<float>(got), points.cols), best);
                ++checked;
            }
            std::printf("subtree of >= %d points around a point: %zu points around point 0\n", min_size,
                        index.subtreeMembers(0, min_size).size());
        }
        EXPECT_GT(checked, 100);
    }
}

TEST(AnnIndex, SubtreeShrinksWithItsMinimumSizeAndNests) {
    for (const PointSet& set : pointSets()) {
        SCOPED_TRACE(set.name);
        const AnnIndex index(set.points, 0.0f);
        const std::vector<int> big = index.subtreeMembers(123, 4000), small = index.subtreeMembers(123, 100);
        EXPECT_LT(small.size(), big.size());
        for (int m : small) EXPECT_NE(std::find(big.begin(), big.end(), m), big.end());
        EXPECT_EQ(static_cast<int>(index.subtreeMembers(123, index.size()).size()), index.size());
    }
}

}  // namespace
}  // namespace analogies

// Approximate nearest neighbour index over one level's PCA-reduced source vectors: FLANN's
// KDTreeSingleIndex (ALGORITHM.md section 1, "ANN index").
#pragma once
#include <limits>
#include <memory>
#include <opencv2/core.hpp>

namespace analogies {

class AnnIndex {
public:
    static constexpr int kLeafSize = 10;

    // `points`: one CV_32F row per source pixel; the index keeps its own reordered copy.
    // eps: a returned point is within (1 + eps) of the true nearest distance.
    AnnIndex(const cv::Mat& points, float eps);
    ~AnnIndex();
    AnnIndex(AnnIndex&&) noexcept;
    AnnIndex& operator=(AnnIndex&&) noexcept;

    int size() const;
    int dims() const;
    // Row of the (approximately) nearest point to `query` (dims() floats), or -1 where no point
    // lies closer than `bound` (squared distance): the bound prunes the tree walk.
    int nearest(const float* query, float bound = std::numeric_limits<float>::max()) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace analogies

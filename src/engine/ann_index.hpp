// Approximate nearest neighbour index over one level's PCA-reduced source vectors: FLANN's
// KDTreeSingleIndex (docs/ALGORITHM.md section 1, "ANN index"), built by FLANN and searched through a
// read-only view of its tree: the whole tree exactly as FLANN's findNeighbors would, or one
// subtree (docs/ALGORITHM.md 2d).
#pragma once
#include <limits>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/model_stream.hpp"

namespace analogies {

class AnnIndex {
public:
    static constexpr int kLeafSize = 10;
    static constexpr int kMaxDims = 64;

    // `points`: one CV_32F row per source pixel; the index keeps its own reordered copy.
    // eps: a returned point is within (1 + eps) of the true nearest distance, where the walk
    // reads no more than max_leaves leaves per query (0: no limit, FLANN's own search).
    AnnIndex(const cv::Mat& points, float eps, int max_leaves = 0);
    ~AnnIndex();
    AnnIndex(AnnIndex&&) noexcept;
    AnnIndex& operator=(AnnIndex&&) noexcept;

    int size() const;
    int dims() const;
    // Row of the (approximately) nearest point to `query` (dims() floats), or -1 where no point
    // lies closer than `bound` (squared distance): the bound prunes the tree walk.
    int nearest(const float* query, float bound = std::numeric_limits<float>::max()) const;

    // The shortcut search of the seed paper (section 4.3): the smallest subtree of the kd-tree
    // that holds `point` and at least `min_size` points, searched alone with the same eps.
    // Returns -1 where no point of it lies closer than `bound`.
    int nearestInSubtree(const float* query, int point, int min_size,
                         float bound = std::numeric_limits<float>::max()) const;
    // The rows of the points in that subtree (for tests and statistics).
    std::vector<int> subtreeMembers(int point, int min_size) const;

    // The index as bytes and back, the same tree point for point. read throws ModelFormatError
    // where the bytes cannot be an index.
    void write(ModelSink& sink) const;
    static AnnIndex read(ModelSource& source);

private:
    AnnIndex() = default;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace analogies

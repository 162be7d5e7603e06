#include "engine/ann_index.hpp"

#include <flann/flann.hpp>
#include <type_traits>

static_assert(FLANN_VERSION_MAJOR_ == 1 && FLANN_VERSION_MINOR_ == 9,
              "the tree view reads FLANN 1.9's KDTreeSingleIndex layout (Debian 12's libflann-dev 1.9.2)");

namespace analogies {
namespace {

using FlannIndex = flann::KDTreeSingleIndex<flann::L2<float>>;

// The single nearest point; ties keep the smaller row so the answer never depends on visit order.
class NearestResult : public flann::ResultSet<float> {
public:
    explicit NearestResult(float bound) : dist_(bound) {}
    bool full() const override { return true; }
    float worstDist() const override { return dist_; }
    void addPoint(float dist, size_t index) override {
        if (dist < dist_ || (dist == dist_ && static_cast<int>(index) < index_)) {
            dist_ = dist;
            index_ = static_cast<int>(index);
        }
    }
    int index() const { return index_; }

private:
    float dist_;
    int index_ = -1;
};

// One node of the view: a leaf holds positions [begin, end) of the tree's permutation; an inner
// node's children split dimension `divfeat` between divlow and divhigh. Every subtree is one
// contiguous range of the permutation.
struct TreeNode {
    int begin = 0, end = 0;
    int divfeat = 0;
    float divlow = 0.0f, divhigh = 0.0f;
    int child1 = -1, child2 = -1;
};

// FLANN keeps its tree private; its one public door is serialize(Archive&), which hands an
// archive every member in order. This archive keeps the permutation and the reordered points
// and copies the node structure, ignoring everything else.
template <typename T, typename = void>
struct IsKdNode : std::false_type {};
template <typename T>
struct IsKdNode<T, std::void_t<decltype(std::declval<const T&>().child1), decltype(std::declval<const T&>().divfeat),
                               decltype(std::declval<const T&>().divhigh), decltype(std::declval<const T&>().right)>>
    : std::true_type {};

class TreeCapture : public flann::serialization::OutputArchive<TreeCapture> {
public:
    std::vector<TreeNode> nodes;
    const std::vector<int>* permutation = nullptr;
    const flann::Matrix<float>* points = nullptr;

    TreeCapture& operator&(const std::vector<int>& v) {
        permutation = &v;
        return *this;
    }
    TreeCapture& operator&(const flann::Matrix<float>& m) {
        points = &m;
        return *this;
    }
    template <typename T>
    TreeCapture& operator&(const T& value) {
        if constexpr (IsKdNode<T>::value) copyNode(value);
        else flann::serialization::Serializer<T>::save(*this, value);
        return *this;
    }
    template <typename T>
    void save(const T&) {}
    void save_binary(const void*, size_t) {}

private:
    template <typename Node>
    int copyNode(const Node& node) {
        const int id = static_cast<int>(nodes.size());
        nodes.emplace_back();
        if (!node.child1) {
            nodes[id].begin = node.left;
            nodes[id].end = node.right;
            return id;
        }
        const int c1 = copyNode(*node.child1), c2 = copyNode(*node.child2);
        nodes[id] = {nodes[c1].begin, nodes[c2].end, node.divfeat, node.divlow, node.divhigh, c1, c2};
        return id;
    }
};

}  // namespace

struct AnnIndex::Impl {
    cv::Mat points;
    FlannIndex index;
    flann::SearchParams search;
    // The tree view
    std::vector<TreeNode> nodes;  // nodes[0] is the root
    const int* permutation = nullptr;  // position -> row
    const float* reordered = nullptr;  // the points in permutation order, `stride` floats apart
    size_t stride = 0;
    std::vector<int> position;  // row -> position

    Impl(const cv::Mat& source, float eps)
        : points(source.isContinuous() ? source : source.clone()),
          index(flann::Matrix<float>(points.ptr<float>(), points.rows, points.cols),
                flann::KDTreeSingleIndexParams(kLeafSize)),
          search(flann::FLANN_CHECKS_UNLIMITED, eps) {
        index.buildIndex();
        TreeCapture capture;
        capture & index;
        CV_Assert(capture.permutation && capture.points && !capture.nodes.empty());
        CV_Assert(static_cast<int>(capture.permutation->size()) == points.rows && capture.nodes[0].end == points.rows);
        nodes = std::move(capture.nodes);
        permutation = capture.permutation->data();
        reordered = (*capture.points)[0];
        stride = capture.points->stride / sizeof(float);
        position.resize(points.rows);
        for (int k = 0; k < points.rows; ++k) position[permutation[k]] = k;
    }

    int subtreeAround(int point, int min_size) const {
        const int pos = position[point];
        int node = 0;
        for (;;) {
            const TreeNode& n = nodes[node];
            if (n.child1 < 0) return node;
            const int child = pos < nodes[n.child1].end ? n.child1 : n.child2;
            if (nodes[child].end - nodes[child].begin < min_size) return node;
            node = child;
        }
    }

    // FLANN's own walk (searchLevel) from `node`: `distance` is a lower bound of the squared
    // distance to the node's cell, kept per axis in `axis`; a branch is skipped when even its
    // bound, shrunk by (1 + eps), cannot beat the best so far.
    void searchNode(int node, const float* query, float distance, float* axis, float eps_factor,
                    NearestResult& result) const {
        const TreeNode& n = nodes[node];
        if (n.child1 < 0) {
            for (int k = n.begin; k < n.end; ++k) {
                const float* p = reordered + k * stride;
                float d = 0.0f;
                for (int i = 0; i < points.cols; ++i) d += (query[i] - p[i]) * (query[i] - p[i]);
                result.addPoint(d, permutation[k]);
            }
            return;
        }
        const float value = query[n.divfeat];
        const bool low_side = (value - n.divlow) + (value - n.divhigh) < 0;
        const float gap = low_side ? value - n.divhigh : value - n.divlow;
        searchNode(low_side ? n.child1 : n.child2, query, distance, axis, eps_factor, result);
        const float saved = axis[n.divfeat];
        const float far_distance = distance + gap * gap - saved;
        if (far_distance * eps_factor <= result.worstDist()) {
            axis[n.divfeat] = gap * gap;
            searchNode(low_side ? n.child2 : n.child1, query, far_distance, axis, eps_factor, result);
            axis[n.divfeat] = saved;
        }
    }
};

AnnIndex::AnnIndex(const cv::Mat& points, float eps) {
    CV_Assert(points.type() == CV_32F && points.rows > 0);
    impl_ = std::make_unique<Impl>(points, eps);
}

AnnIndex::~AnnIndex() = default;
AnnIndex::AnnIndex(AnnIndex&&) noexcept = default;
AnnIndex& AnnIndex::operator=(AnnIndex&&) noexcept = default;

int AnnIndex::size() const { return impl_->points.rows; }
int AnnIndex::dims() const { return impl_->points.cols; }

int AnnIndex::nearest(const float* query, float bound) const {
    NearestResult result(bound);
    impl_->index.findNeighbors(result, query, impl_->search);
    return result.index();
}

int AnnIndex::nearestInSubtree(const float* query, int point, int min_size, float bound) const {
    NearestResult result(bound);
    float axis[64] = {};  // per-axis bounds; the subtree's own cell is not known, so they start at 0
    CV_Assert(dims() <= 64);
    impl_->searchNode(impl_->subtreeAround(point, min_size), query, 0.0f, axis, 1.0f + impl_->search.eps, result);
    return result.index();
}

std::vector<int> AnnIndex::subtreeMembers(int point, int min_size) const {
    const TreeNode& n = impl_->nodes[impl_->subtreeAround(point, min_size)];
    return std::vector<int>(impl_->permutation + n.begin, impl_->permutation + n.end);
}

}  // namespace analogies

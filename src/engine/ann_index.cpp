#include "engine/ann_index.hpp"

#include <flann/flann.hpp>
#include <type_traits>

static_assert(FLANN_VERSION_MAJOR_ == 1 && FLANN_VERSION_MINOR_ == 9,
              "the tree view reads FLANN 1.9's KDTreeSingleIndex layout (Debian 12's libflann-dev 1.9.2)");

namespace analogies {
namespace {

using FlannIndex = flann::KDTreeSingleIndex<flann::L2<float>>;

// The single nearest point; ties keep the smaller row so the answer never depends on visit order.
class NearestResult {
public:
    explicit NearestResult(float bound) : dist_(bound) {}
    float worstDist() const { return dist_; }
    void addPoint(float dist, int index) {
        if (dist < dist_ || (dist == dist_ && index < index_)) {
            dist_ = dist;
            index_ = index;
        }
    }
    int index() const { return index_; }

private:
    float dist_;
    int index_ = -1;
};

// FLANN's L2<float>: squared distance four dimensions at a time, in FLANN's order of operations
// (so that every distance, and so every answer, is FLANN's own), given up once past `worst`.
inline float flannL2(const float* a, const float* b, int size, float worst) {
    float result = 0.0f;
    int i = 0;
    for (; i + 3 < size; i += 4) {
        const float d0 = a[i] - b[i], d1 = a[i + 1] - b[i + 1], d2 = a[i + 2] - b[i + 2], d3 = a[i + 3] - b[i + 3];
        result += d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3;
        if (worst > 0 && result > worst) return result;
    }
    for (; i < size; ++i) {
        const float d = a[i] - b[i];
        result += d * d;
    }
    return result;
}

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
    float eps_factor;  // 1 + eps, as FLANN computes it
    std::vector<float> low, high;  // the bounding box of all points: the root's cell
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
          eps_factor(1.0f + eps) {
        index.buildIndex();
        cv::Mat low_row, high_row;
        cv::reduce(points, low_row, 0, cv::REDUCE_MIN);
        cv::reduce(points, high_row, 0, cv::REDUCE_MAX);
        low.assign(low_row.begin<float>(), low_row.end<float>());
        high.assign(high_row.begin<float>(), high_row.end<float>());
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

    // FLANN's own walk (KDTreeSingleIndex::searchLevel) from `node`, without its virtual calls
    // and per-query allocation: `distance` is a lower bound of the squared distance to the
    // node's cell, kept per axis in `axis`; a branch is skipped when even its bound, grown by
    // (1 + eps), cannot beat the best so far. From the root this answers as FLANN's
    // findNeighbors does, point for point.
    void searchNode(int node, const float* query, float distance, float* axis, NearestResult& result) const {
        const TreeNode& n = nodes[node];
        if (n.child1 < 0) {
            const float worst = result.worstDist();
            for (int k = n.begin; k < n.end; ++k) {
                const float d = flannL2(query, reordered + k * stride, points.cols, worst);
                if (d < worst) result.addPoint(d, permutation[k]);
            }
            return;
        }
        const float value = query[n.divfeat];
        const bool low_side = (value - n.divlow) + (value - n.divhigh) < 0;
        const float gap = low_side ? value - n.divhigh : value - n.divlow;
        searchNode(low_side ? n.child1 : n.child2, query, distance, axis, result);
        const float saved = axis[n.divfeat];
        const float far_distance = distance + gap * gap - saved;
        axis[n.divfeat] = gap * gap;
        if (far_distance * eps_factor <= result.worstDist())
            searchNode(low_side ? n.child2 : n.child1, query, far_distance, axis, result);
        axis[n.divfeat] = saved;
    }
};

AnnIndex::AnnIndex(const cv::Mat& points, float eps) {
    CV_Assert(points.type() == CV_32F && points.rows > 0 && points.cols <= kMaxDims);
    impl_ = std::make_unique<Impl>(points, eps);
}

AnnIndex::~AnnIndex() = default;
AnnIndex::AnnIndex(AnnIndex&&) noexcept = default;
AnnIndex& AnnIndex::operator=(AnnIndex&&) noexcept = default;

int AnnIndex::size() const { return impl_->points.rows; }
int AnnIndex::dims() const { return impl_->points.cols; }

int AnnIndex::nearest(const float* query, float bound) const {
    // The distance to the root's cell, per axis, as FLANN's computeInitialDistances gives it.
    float axis[kMaxDims] = {};
    float distance = 0.0f;
    for (int i = 0; i < dims(); ++i) {
        if (query[i] < impl_->low[i]) {
            axis[i] = (query[i] - impl_->low[i]) * (query[i] - impl_->low[i]);
            distance += axis[i];
        }
        if (query[i] > impl_->high[i]) {
            axis[i] = (query[i] - impl_->high[i]) * (query[i] - impl_->high[i]);
            distance += axis[i];
        }
    }
    NearestResult result(bound);
    impl_->searchNode(0, query, distance, axis, result);
    return result.index();
}

int AnnIndex::nearestInSubtree(const float* query, int point, int min_size, float bound) const {
    NearestResult result(bound);
    float axis[kMaxDims] = {};  // per-axis bounds; the subtree's own cell is not known, so they start at 0
    impl_->searchNode(impl_->subtreeAround(point, min_size), query, 0.0f, axis, result);
    return result.index();
}

std::vector<int> AnnIndex::subtreeMembers(int point, int min_size) const {
    const TreeNode& n = impl_->nodes[impl_->subtreeAround(point, min_size)];
    return std::vector<int>(impl_->permutation + n.begin, impl_->permutation + n.end);
}

}  // namespace analogies

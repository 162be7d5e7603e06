#include "engine/ann_index.hpp"

#include <algorithm>
#include <cstdlib>
#include <flann/flann.hpp>
#include <limits>
#include <new>
#include <type_traits>

#include "engine/huge_pages.hpp"
#include "engine/simd.hpp"

static_assert(FLANN_VERSION_MAJOR_ == 1 && FLANN_VERSION_MINOR_ == 9,
              "the tree view reads FLANN 1.9's KDTreeSingleIndex layout (Debian 12's libflann-dev 1.9.2)");

namespace analogies {
namespace {

using FlannIndex = flann::KDTreeSingleIndex<flann::L2<float>>;

// The single nearest point; ties keep the smaller row so the answer never depends on visit order.
// The walk reads at most `leaves` leaves.
class NearestResult {
public:
    NearestResult(float bound, int leaves) : dist_(bound), leaves_left_(leaves) {}
    float worstDist() const { return dist_; }
    bool leavesLeft() const { return leaves_left_ > 0; }
    void readLeaf() { --leaves_left_; }
    void addPoint(float dist, int index) {
        if (dist < dist_ || (dist == dist_ && index < index_)) {
            dist_ = dist;
            index_ = index;
        }
    }
    int index() const { return index_; }

private:
    float dist_;
    int leaves_left_;
    int index_ = -1;
};

// The squared distances from `query` to the eight points of a leaf's `block` (`dims` Lanes; lane
// i holds its point 8b + i), in the order of operations of FLANN's L2<float> (four dimensions a
// group, then one at a time), so that every distance, and so every answer, is FLANN's own. FLANN
// gives up on a point once its partial sum passes the best so far; the full sum is larger still,
// so it loses all the same.
ANALOGIES_AVX2_CLONE
void leafDistances(const Lanes* block, const float* query, int dims, float* out) {
    Lanes result = {};
    int i = 0;
    for (; i + 3 < dims; i += 4) {
        const Lanes d0 = block[i] - query[i], d1 = block[i + 1] - query[i + 1], d2 = block[i + 2] - query[i + 2],
                    d3 = block[i + 3] - query[i + 3];
        result += d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3;
    }
    for (; i < dims; ++i) {
        const Lanes d = block[i] - query[i];
        result += d * d;
    }
    for (int lane = 0; lane < kLanes; ++lane) out[lane] = result[lane];
}

// One node of the view: a leaf holds positions [begin, end) of the tree's permutation, its points
// in Lanes blocks from `block` on; an inner node's children split dimension `divfeat` between
// divlow and divhigh. Every subtree is one contiguous range of the permutation.
struct TreeNode {
    int begin = 0, end = 0;
    int divfeat = 0;
    float divlow = 0.0f, divhigh = 0.0f;
    int child1 = -1, child2 = -1;
    int block = -1;

    // Whether a query with `value` on the split axis is nearer child1's side, as FLANN decides
    // it, and its distance along that axis to the other child's cell.
    bool nearIsChild1(float value) const { return (value - divlow) + (value - divhigh) < 0; }
    float farGap(float value) const { return nearIsChild1(value) ? value - divhigh : value - divlow; }
};

// FLANN keeps its tree private; its one public door is serialize(Archive&), which hands an
// archive every member in order. This archive keeps the permutation and copies the root's
// bounding box and the node structure, ignoring everything else.
template <typename T, typename = void>
struct IsKdNode : std::false_type {};
template <typename T>
struct IsKdNode<T, std::void_t<decltype(std::declval<const T&>().child1), decltype(std::declval<const T&>().divfeat),
                               decltype(std::declval<const T&>().divhigh), decltype(std::declval<const T&>().right)>>
    : std::true_type {};

template <typename T, typename = void>
struct IsInterval : std::false_type {};
template <typename T>
struct IsInterval<T, std::void_t<decltype(std::declval<const T&>().low), decltype(std::declval<const T&>().high)>>
    : std::true_type {};

class TreeCapture : public flann::serialization::OutputArchive<TreeCapture> {
public:
    std::vector<TreeNode> nodes;
    const std::vector<int>* permutation = nullptr;
    std::vector<float> low, high;  // the root's bounding box, one interval per dimension

    TreeCapture& operator&(const std::vector<int>& v) {
        permutation = &v;
        return *this;
    }
    template <typename T>
    TreeCapture& operator&(const T& value) {
        if constexpr (IsKdNode<T>::value) {
            copyNode(value);
        } else if constexpr (IsInterval<T>::value) {
            low.push_back(value.low);
            high.push_back(value.high);
        } else {
            flann::serialization::Serializer<T>::save(*this, value);
        }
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
    int size, dims;
    float eps_factor;  // 1 + eps, as FLANN computes it
    int max_leaves;
    std::vector<float> low, high;  // the bounding box of all points (FLANN's): the root's cell
    // The tree view
    std::vector<TreeNode> nodes;  // nodes[0] is the root
    std::vector<int> permutation;  // position -> row
    std::vector<int> position;     // row -> position
    cv::Mat blocks;                // each leaf's points: a row of dims Lanes per eight points

    // FLANN's pool allocator gives null where malloc fails, and writes through it: a process at
    // its memory limit (ulimit -v) crashed building a tree. Asking first for room for the tree's
    // nodes and indices makes that, mostly, std::bad_alloc: said as out of memory.
    static void requireRoomForTree(int points) {
        const size_t bytes =
            (2 * static_cast<size_t>(points) / kLeafSize + 64) * 64 + 4 * static_cast<size_t>(points) + (1 << 20);
        void* room = std::malloc(bytes);
        if (!room) throw std::bad_alloc();
        std::free(room);
    }

    Impl() = default;
    Impl(const cv::Mat& source, float eps, int leaves)
        : size(source.rows), dims(source.cols), eps_factor(1.0f + eps),
          max_leaves(leaves > 0 ? leaves : std::numeric_limits<int>::max()) {
        const cv::Mat points = source.isContinuous() ? source : source.clone();
        requireRoomForTree(size);
        // Not reordered: the view keeps its own copy of the points, in leaf blocks.
        FlannIndex index(flann::Matrix<float>(const_cast<float*>(points.ptr<float>()), size, dims),
                         flann::KDTreeSingleIndexParams(kLeafSize, false));
        index.buildIndex();
        TreeCapture capture;
        capture.nodes.reserve(2 * size);  // at most 2n - 1 nodes; a page is touched only once used
        capture & index;
        CV_Assert(capture.permutation && !capture.nodes.empty() && static_cast<int>(capture.low.size()) == dims);
        CV_Assert(static_cast<int>(capture.permutation->size()) == size && capture.nodes[0].end == size);
        nodes = std::move(capture.nodes);
        low = std::move(capture.low);
        high = std::move(capture.high);
        permutation = *capture.permutation;
        fillPositions();
        int rows = 0;
        for (TreeNode& n : nodes)
            if (n.child1 < 0) {
                n.block = rows;
                rows += (n.end - n.begin + kLanes - 1) / kLanes;
            }
        blocks = hugePageMat(rows, dims * kLanes, CV_32F);  // rows of dims x 32 bytes stay 32-byte aligned
        blocks.setTo(0.0f);
        for (const TreeNode& n : nodes)
            for (int k = 0; n.child1 < 0 && k < n.end - n.begin; ++k) {
                const float* point = points.ptr<float>(permutation[n.begin + k]);
                float* block = blocks.ptr<float>(n.block + k / kLanes);
                for (int i = 0; i < dims; ++i) block[i * kLanes + k % kLanes] = point[i];
            }
    }

    // position from permutation; false where permutation is not one.
    bool fillPositions() {
        position.assign(size, -1);
        for (int k = 0; k < size; ++k) {
            const int row = permutation[k];
            if (row < 0 || row >= size || position[row] >= 0) return false;
            position[row] = k;
        }
        return true;
    }

    // Whether a tree read back is one the walks can follow: children after their parent, ranges
    // inside the permutation, leaves' blocks inside the block matrix.
    bool wellFormed() const {
        const int count = static_cast<int>(nodes.size());
        if (count == 0 || nodes[0].begin != 0 || nodes[0].end != size) return false;
        for (int id = 0; id < count; ++id) {
            const TreeNode& n = nodes[id];
            if (n.begin < 0 || n.begin > n.end || n.end > size) return false;
            if (n.child1 < 0) {
                const int rows = (n.end - n.begin + kLanes - 1) / kLanes;
                if (n.child2 >= 0 || n.block < 0 || n.block > blocks.rows - rows) return false;
            } else if (n.child1 <= id || n.child2 <= id || n.child1 >= count || n.child2 >= count ||
                       n.divfeat < 0 || n.divfeat >= dims) {
                return false;
            }
        }
        return true;
    }

    // The distance from `query` to the root's cell, per axis into `axis`, as FLANN's
    // computeInitialDistances gives it.
    float rootDistance(const float* query, float* axis) const;

    // The smallest subtree that holds `point` and at least `min_size` points. With a query, the
    // walk also keeps its `distance` and `axis` as the whole-tree search would have them on
    // arriving there, from their values at the root: a bound of the distance to the subtree's cell.
    int subtreeAround(int point, int min_size, const float* query = nullptr, float* distance = nullptr,
                      float* axis = nullptr) const {
        const int pos = position[point];
        int node = 0;
        for (;;) {
            const TreeNode& n = nodes[node];
            if (n.child1 < 0) return node;
            const int child = pos < nodes[n.child1].end ? n.child1 : n.child2;
            if (nodes[child].end - nodes[child].begin < min_size) return node;
            if (query && (child == n.child1) != n.nearIsChild1(query[n.divfeat])) {
                const float gap = n.farGap(query[n.divfeat]);
                *distance += gap * gap - axis[n.divfeat];
                axis[n.divfeat] = gap * gap;
            }
            node = child;
        }
    }

    // FLANN's own walk (KDTreeSingleIndex::searchLevel) from `node`, without its virtual calls
    // and per-query allocation: `distance` is a lower bound of the squared distance to the
    // node's cell, kept per axis in `axis`; a branch is skipped when even its bound, grown by
    // (1 + eps), cannot beat the best so far. Without a leaf limit, from the root this answers
    // as FLANN's findNeighbors does, point for point. The limit ends the walk's backtracking;
    // the first leaf, the query's own cell, is always read.
    void searchNode(int node, const float* query, float distance, float* axis, NearestResult& result) const {
        const TreeNode& n = nodes[node];
        if (n.child1 < 0) {
            result.readLeaf();
            const float worst = result.worstDist();
            float distances[kLanes];
            for (int first = n.begin; first < n.end; first += kLanes) {
                leafDistances(blocks.ptr<Lanes>(n.block + (first - n.begin) / kLanes), query, dims, distances);
                for (int k = first; k < std::min(first + kLanes, n.end); ++k)
                    if (distances[k - first] < worst) result.addPoint(distances[k - first], permutation[k]);
            }
            return;
        }
        const bool low_side = n.nearIsChild1(query[n.divfeat]);
        const float gap = n.farGap(query[n.divfeat]);
        searchNode(low_side ? n.child1 : n.child2, query, distance, axis, result);
        const float saved = axis[n.divfeat];
        const float far_distance = distance + gap * gap - saved;
        axis[n.divfeat] = gap * gap;
        if (far_distance * eps_factor <= result.worstDist() && result.leavesLeft())
            searchNode(low_side ? n.child2 : n.child1, query, far_distance, axis, result);
        axis[n.divfeat] = saved;
    }
};

AnnIndex::AnnIndex(const cv::Mat& points, float eps, int max_leaves) {
    CV_Assert(points.type() == CV_32F && points.rows > 0 && points.cols <= kMaxDims);
    impl_ = std::make_unique<Impl>(points, eps, max_leaves);
}

AnnIndex::~AnnIndex() = default;
AnnIndex::AnnIndex(AnnIndex&&) noexcept = default;
AnnIndex& AnnIndex::operator=(AnnIndex&&) noexcept = default;

int AnnIndex::size() const { return impl_->size; }
int AnnIndex::dims() const { return impl_->dims; }

float AnnIndex::Impl::rootDistance(const float* query, float* axis) const {
    float distance = 0.0f;
    for (int i = 0; i < dims; ++i) {
        axis[i] = 0.0f;
        if (query[i] < low[i]) {
            axis[i] = (query[i] - low[i]) * (query[i] - low[i]);
            distance += axis[i];
        }
        if (query[i] > high[i]) {
            axis[i] = (query[i] - high[i]) * (query[i] - high[i]);
            distance += axis[i];
        }
    }
    return distance;
}

int AnnIndex::nearest(const float* query, float bound) const {
    float axis[kMaxDims];
    const float distance = impl_->rootDistance(query, axis);
    NearestResult result(bound, impl_->max_leaves);
    impl_->searchNode(0, query, distance, axis, result);
    return result.index();
}

int AnnIndex::nearestInSubtree(const float* query, int point, int min_size, float bound) const {
    float axis[kMaxDims];
    float distance = impl_->rootDistance(query, axis);
    const int node = impl_->subtreeAround(point, min_size, query, &distance, axis);
    NearestResult result(bound, impl_->max_leaves);
    if (distance * impl_->eps_factor <= bound) impl_->searchNode(node, query, distance, axis, result);
    return result.index();
}

void AnnIndex::write(ModelSink& sink) const {
    const Impl& i = *impl_;
    writeValue<int32_t>(sink, i.size);
    writeValue<int32_t>(sink, i.dims);
    writeValue(sink, i.eps_factor);
    writeValue<int32_t>(sink, i.max_leaves);
    writeVector(sink, i.low);
    writeVector(sink, i.high);
    writeVector(sink, i.nodes);
    writeVector(sink, i.permutation);
    writeMat(sink, i.blocks);
}

AnnIndex AnnIndex::read(ModelSource& source) {
    auto i = std::make_unique<Impl>();
    i->size = readValue<int32_t>(source);
    i->dims = readValue<int32_t>(source);
    i->eps_factor = readValue<float>(source);
    i->max_leaves = readValue<int32_t>(source);
    i->low = readVector<float>(source);
    i->high = readVector<float>(source);
    i->nodes = readVector<TreeNode>(source);
    i->permutation = readVector<int>(source);
    i->blocks = readMat(source);
    const bool header_ok = i->size > 0 && i->dims > 0 && i->dims <= kMaxDims && i->eps_factor >= 1.0f &&
                           i->max_leaves > 0 && static_cast<int>(i->low.size()) == i->dims &&
                           static_cast<int>(i->high.size()) == i->dims &&
                           static_cast<int>(i->permutation.size()) == i->size && i->blocks.type() == CV_32F &&
                           i->blocks.cols == i->dims * kLanes;
    if (!header_ok || !i->fillPositions() || !i->wellFormed()) throw ModelFormatError("not a well-formed ANN index");
    AnnIndex index;
    index.impl_ = std::move(i);
    return index;
}

std::vector<int> AnnIndex::subtreeMembers(int point, int min_size) const {
    const TreeNode& n = impl_->nodes[impl_->subtreeAround(point, min_size)];
    return std::vector<int>(impl_->permutation.begin() + n.begin, impl_->permutation.begin() + n.end);
}

}  // namespace analogies

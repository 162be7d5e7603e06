#include "engine/ann_index.hpp"

#include <flann/flann.hpp>

static_assert(FLANN_VERSION_MAJOR_ == 1 && FLANN_VERSION_MINOR_ == 9,
              "the engine is written against FLANN 1.9 (Debian 12's libflann-dev 1.9.2)");

namespace analogies {
namespace {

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

}  // namespace

struct AnnIndex::Impl {
    cv::Mat points;
    flann::KDTreeSingleIndex<flann::L2<float>> index;
    flann::SearchParams search;

    Impl(const cv::Mat& source, float eps)
        : points(source.isContinuous() ? source : source.clone()),
          index(flann::Matrix<float>(points.ptr<float>(), points.rows, points.cols),
                flann::KDTreeSingleIndexParams(kLeafSize)),
          search(flann::FLANN_CHECKS_UNLIMITED, eps) {
        index.buildIndex();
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

}  // namespace analogies

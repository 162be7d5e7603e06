#include "engine/pca.hpp"

#include <algorithm>

#include "engine/huge_pages.hpp"
#include "engine/simd.hpp"
#include "engine/workers.hpp"

namespace analogies {

int PcaProjection::fitStep(int rows) {
    constexpr int kMaxFitRows = 16384;  // enough to estimate a 55 x 55 covariance well
    return (rows + kMaxFitRows - 1) / kMaxFitRows;
}

PcaProjection::PcaProjection(const cv::Mat& samples, int dims) {
    CV_Assert(samples.type() == CV_32F && samples.rows > 0);
    const cv::PCA pca(samples, cv::noArray(), cv::PCA::DATA_AS_ROW, std::min(dims, samples.cols));
    pca.mean.convertTo(mean_, CV_32F);
    pca.eigenvectors.convertTo(basis_, CV_32F);
    layOutColumns();
}

void PcaProjection::layOutColumns() {
    // create + setTo, not Mat::zeros: a MatExpr goes through a singleton that OpenCV makes on
    // first use, and pyramid levels are fitted side by side (ThreadSanitizer cannot see the
    // uninstrumented library's guard, and reports the race).
    columns_.create(basis_.cols, (basis_.rows + kLanes - 1) / kLanes * kLanes, CV_32F);
    columns_.setTo(0);
    cv::Mat(basis_.t()).copyTo(columns_.colRange(0, basis_.rows));
}

void PcaProjection::write(ModelSink& sink) const {
    writeMat(sink, mean_);
    writeMat(sink, basis_);
}

PcaProjection PcaProjection::read(ModelSource& source) {
    PcaProjection pca;
    pca.mean_ = readMat(source);
    pca.basis_ = readMat(source);
    if (pca.mean_.type() != CV_32F || pca.basis_.type() != CV_32F || pca.mean_.rows != 1 || pca.basis_.rows < 1 ||
        pca.mean_.cols != pca.basis_.cols)
        throw ModelFormatError("not a well-formed PCA projection");
    pca.layOutColumns();
    return pca;
}

// Eight components at a time, each summed over the input dimensions in order as a plain dot
// product would be.
ANALOGIES_AVX2_CLONE
void PcaProjection::project(const float* in, float* out) const {
    const float* mean = mean_.ptr<float>();
    const int blocks = columns_.cols / kLanes;
    for (int b = 0; b < blocks; ++b) {
        Lanes sum = {};
        for (int j = 0; j < columns_.rows; ++j) sum += columns_.ptr<Lanes>(j)[b] * (in[j] - mean[j]);
        for (int k = b * kLanes; k < std::min((b + 1) * kLanes, basis_.rows); ++k) out[k] = sum[k - b * kLanes];
    }
}

cv::Mat PcaProjection::projectRows(const cv::Mat& rows) const {
    cv::Mat out = hugePageMat(rows.rows, outputDims(), CV_32F);
    parallelForRanges(rows.rows, [&](int begin, int end) {
        for (int i = begin; i < end; ++i) project(rows.ptr<float>(i), out.ptr<float>(i));
    });
    return out;
}

cv::Mat PcaProjection::backProjectRows(const cv::Mat& projected) const {
    cv::Mat out = projected * basis_;
    for (int i = 0; i < out.rows; ++i) out.row(i) += mean_;
    return out;
}

}  // namespace analogies

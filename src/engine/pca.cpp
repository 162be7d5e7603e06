#include "engine/pca.hpp"

#include <algorithm>

namespace analogies {
namespace {

// Enough rows to estimate a 55 x 55 covariance well; a fixed stride keeps the fit deterministic.
constexpr int kMaxFitRows = 16384;

cv::Mat strideSample(const cv::Mat& rows) {
    if (rows.rows <= kMaxFitRows) return rows;
    const int stride = (rows.rows + kMaxFitRows - 1) / kMaxFitRows;
    cv::Mat sample((rows.rows + stride - 1) / stride, rows.cols, rows.type());
    for (int i = 0; i < sample.rows; ++i) rows.row(i * stride).copyTo(sample.row(i));
    return sample;
}

}  // namespace

PcaProjection::PcaProjection(const cv::Mat& samples, int dims) {
    CV_Assert(samples.type() == CV_32F && samples.rows > 0);
    const cv::PCA pca(strideSample(samples), cv::noArray(), cv::PCA::DATA_AS_ROW,
                      std::min(dims, samples.cols));
    pca.mean.convertTo(mean_, CV_32F);
    pca.eigenvectors.convertTo(basis_, CV_32F);
}

void PcaProjection::project(const float* in, float* out) const {
    const float* mean = mean_.ptr<float>();
    for (int k = 0; k < basis_.rows; ++k) {
        const float* axis = basis_.ptr<float>(k);
        float sum = 0.0f;
        for (int j = 0; j < basis_.cols; ++j) sum += axis[j] * (in[j] - mean[j]);
        out[k] = sum;
    }
}

cv::Mat PcaProjection::projectRows(const cv::Mat& rows) const {
    cv::Mat out(rows.rows, outputDims(), CV_32F);
    cv::parallel_for_(cv::Range(0, rows.rows), [&](const cv::Range& range) {
        for (int i = range.start; i < range.end; ++i) project(rows.ptr<float>(i), out.ptr<float>(i));
    });
    return out;
}

cv::Mat PcaProjection::backProjectRows(const cv::Mat& projected) const {
    cv::Mat out = projected * basis_;
    for (int i = 0; i < out.rows; ++i) out.row(i) += mean_;
    return out;
}

}  // namespace analogies

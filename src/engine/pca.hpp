// Principal components of a level's source vectors: the ANN index searches in this subspace,
// while BestMatch compares the full vectors.
#pragma once
#include <opencv2/core.hpp>

#include "engine/model_stream.hpp"

namespace analogies {

class PcaProjection {
public:
    PcaProjection() = default;
    // Fits on the rows of `samples` (CV_32F); keeps min(dims, samples.cols) components.
    PcaProjection(const cv::Mat& samples, int dims);
    // Of `rows` vectors, a fit reads every fitStep(rows)-th: at most 16384 of them, and a fixed
    // stride keeps the fit deterministic.
    static int fitStep(int rows);

    int inputDims() const { return basis_.cols; }
    int outputDims() const { return basis_.rows; }

    void project(const float* in, float* out) const;
    cv::Mat projectRows(const cv::Mat& rows) const;
    cv::Mat backProjectRows(const cv::Mat& projected) const;

    void write(ModelSink& sink) const;
    static PcaProjection read(ModelSource& source);  // throws ModelFormatError

private:
    void layOutColumns();

    cv::Mat mean_;   // 1 x input dimensions
    cv::Mat basis_;  // outputDims x input dimensions, one component per row
    cv::Mat columns_;  // basis_ transposed, its rows padded with zeros to whole Lanes
};

}  // namespace analogies

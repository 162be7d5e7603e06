#include "engine/model_stream.hpp"

#include "engine/huge_pages.hpp"

namespace analogies {

void writeMat(ModelSink& sink, const cv::Mat& m) {
    CV_Assert(m.dims <= 2);
    writeValue<int32_t>(sink, m.rows);
    writeValue<int32_t>(sink, m.cols);
    writeValue<int32_t>(sink, m.type());
    const size_t row_bytes = static_cast<size_t>(m.cols) * m.elemSize();
    if (m.isContinuous()) {
        sink.write(m.ptr(), row_bytes * m.rows);
        return;
    }
    for (int y = 0; y < m.rows; ++y) sink.write(m.ptr(y), row_bytes);
}

cv::Mat readMat(ModelSource& source) {
    const auto rows = readValue<int32_t>(source), cols = readValue<int32_t>(source), type = readValue<int32_t>(source);
    if (rows < 0 || cols < 0 || (type != CV_8UC3 && type != CV_32F && type != CV_32S))
        throw ModelFormatError("a matrix of an impossible shape or type");
    const size_t bytes = static_cast<size_t>(rows) * cols * CV_ELEM_SIZE(type);
    if (bytes > source.remaining()) throw ModelFormatError("a matrix larger than the bytes left");
    cv::Mat m = hugePageMat(rows, cols, type);
    source.read(m.ptr(), bytes);
    return m;
}

}  // namespace analogies

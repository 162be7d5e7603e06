// Bytes in and out of a prepared style model. The engine writes and reads its models through
// these two interfaces; where the bytes live (a cache file) is the caller's business.
#pragma once
#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace analogies {

// Bytes that cannot be a model: truncated, or a size or index out of range.
class ModelFormatError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class ModelSink {
public:
    virtual ~ModelSink() = default;
    virtual void write(const void* data, size_t bytes) = 0;
};

class ModelSource {
public:
    virtual ~ModelSource() = default;
    // Exactly `bytes` bytes, or throws ModelFormatError (truncated) or the source's own error.
    virtual void read(void* data, size_t bytes) = 0;
    // Bytes left: a size read from the stream is checked against it before anything is allocated.
    virtual size_t remaining() const = 0;
};

template <typename T>
void writeValue(ModelSink& sink, const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    sink.write(&value, sizeof value);
}

template <typename T>
T readValue(ModelSource& source) {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    source.read(&value, sizeof value);
    return value;
}

template <typename T>
void writeVector(ModelSink& sink, const std::vector<T>& v) {
    writeValue<uint64_t>(sink, v.size());
    sink.write(v.data(), v.size() * sizeof(T));
}

template <typename T>
std::vector<T> readVector(ModelSource& source) {
    const auto count = readValue<uint64_t>(source);
    if (count > source.remaining() / sizeof(T)) throw ModelFormatError("a list longer than the bytes left");
    std::vector<T> v(count);
    source.read(v.data(), count * sizeof(T));
    return v;
}

// A 2-D matrix: rows, cols, type, then its pixels row by row.
void writeMat(ModelSink& sink, const cv::Mat& m);
// Storage from 2 MiB up on huge pages (hugePageMat), as a freshly built model's.
cv::Mat readMat(ModelSource& source);

}  // namespace analogies

// A 64-bit hash of bytes fed in pieces of any size: the key of a prepared style model (its example
// pair's pixels) and the checksum of a style model written out. It tells a changed or damaged
// input from the same one; it is not meant to resist a forger.
#pragma once
#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>

namespace analogies {

class ContentHash {
public:
    void add(const void* data, size_t bytes);
    // Its size, type and pixels, row by row (so that padding between rows does not count).
    void addMat(const cv::Mat& m);
    uint64_t value() const;

private:
    static constexpr size_t kBlock = 32;  // four 64-bit lanes, mixed independently
    void mixBlock(const uint8_t* block);

    uint64_t lanes_[4] = {0x9E3779B185EBCA87ull, 0xC2B2AE3D27D4EB4Full, 0x165667B19E3779F9ull,
                          0x85EBCA77C2B2AE63ull};
    uint8_t pending_[kBlock] = {};
    size_t pending_bytes_ = 0;
    uint64_t total_bytes_ = 0;
};

}  // namespace analogies

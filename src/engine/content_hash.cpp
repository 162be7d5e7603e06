#include "engine/content_hash.hpp"

#include <algorithm>
#include <cstring>

namespace analogies {
namespace {

constexpr uint64_t kPrime1 = 0x9E3779B185EBCA87ull;
constexpr uint64_t kPrime2 = 0xC2B2AE3D27D4EB4Full;

inline uint64_t rotl(uint64_t v, int bits) { return (v << bits) | (v >> (64 - bits)); }

inline uint64_t round64(uint64_t lane, uint64_t word) { return rotl(lane + word * kPrime2, 31) * kPrime1; }

inline uint64_t load64(const uint8_t* p) {
    uint64_t v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

}  // namespace

void ContentHash::mixBlock(const uint8_t* block) {
    for (int i = 0; i < 4; ++i) lanes_[i] = round64(lanes_[i], load64(block + 8 * i));
}

void ContentHash::add(const void* data, size_t bytes) {
    const auto* p = static_cast<const uint8_t*>(data);
    total_bytes_ += bytes;
    if (pending_bytes_ > 0) {
        const size_t take = std::min(bytes, kBlock - pending_bytes_);
        std::memcpy(pending_ + pending_bytes_, p, take);
        pending_bytes_ += take;
        p += take;
        bytes -= take;
        if (pending_bytes_ < kBlock) return;
        mixBlock(pending_);
        pending_bytes_ = 0;
    }
    for (; bytes >= kBlock; p += kBlock, bytes -= kBlock) mixBlock(p);
    std::memcpy(pending_, p, bytes);
    pending_bytes_ = bytes;
}

void ContentHash::addMat(const cv::Mat& m) {
    const int header[3] = {m.rows, m.cols, m.type()};
    add(header, sizeof header);
    const size_t row_bytes = static_cast<size_t>(m.cols) * m.elemSize();
    for (int y = 0; y < m.rows; ++y) add(m.ptr(y), row_bytes);
}

uint64_t ContentHash::value() const {
    uint64_t h = rotl(lanes_[0], 1) + rotl(lanes_[1], 7) + rotl(lanes_[2], 12) + rotl(lanes_[3], 18);
    for (uint64_t lane : lanes_) h = (h ^ round64(0, lane)) * kPrime1 + kPrime2;
    h += total_bytes_;
    size_t i = 0;
    for (; i + 8 <= pending_bytes_; i += 8) h = rotl(h ^ round64(0, load64(pending_ + i)), 27) * kPrime1 + kPrime2;
    for (; i < pending_bytes_; ++i) h = rotl(h ^ (pending_[i] * kPrime1), 11) * kPrime2;
    h ^= h >> 33;
    h *= kPrime2;
    h ^= h >> 29;
    h *= kPrime1;
    h ^= h >> 32;
    return h;
}

}  // namespace analogies

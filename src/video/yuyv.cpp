#include "video/yuyv.hpp"

#include <cstdint>

namespace analogies {
namespace {

// BT.601 (Kr 0.299, Kb 0.114) scaled to limited range (219 and 224 levels) in 16.16 fixed point;
// the offsets (16 or 128 levels, and half a level to round) keep every sum positive.
constexpr int kShift = 16;
constexpr int kYr = 16829, kYg = 33039, kYb = 6416;
constexpr int kUr = -9714, kUg = -19070, kUb = 28784;  // each row of chroma sums to 0: grey stays grey
constexpr int kVr = 28784, kVg = -24103, kVb = -4681;

inline uint8_t luma(int b, int g, int r) {
    return static_cast<uint8_t>((kYr * r + kYg * g + kYb * b + (16 << kShift) + (1 << (kShift - 1))) >> kShift);
}

// Of the sums of two pixels: the pair's mean chroma.
inline uint8_t blueDifference(int b2, int g2, int r2) {
    return static_cast<uint8_t>((kUr * r2 + kUg * g2 + kUb * b2 + (256 << kShift) + (1 << kShift)) >> (kShift + 1));
}
inline uint8_t redDifference(int b2, int g2, int r2) {
    return static_cast<uint8_t>((kVr * r2 + kVg * g2 + kVb * b2 + (256 << kShift) + (1 << kShift)) >> (kShift + 1));
}

}  // namespace

void bgrToYuyv(const cv::Mat& bgr, cv::Mat& yuyv, size_t bytes_per_line) {
    CV_Assert(bgr.type() == CV_8UC3 && bgr.cols % 2 == 0 && bytes_per_line >= 2 * static_cast<size_t>(bgr.cols));
    yuyv.create(bgr.rows, static_cast<int>(bytes_per_line), CV_8UC1);
    if (bytes_per_line > 2 * static_cast<size_t>(bgr.cols)) yuyv.setTo(0);
    for (int y = 0; y < bgr.rows; ++y) {
        const uint8_t* in = bgr.ptr<uint8_t>(y);
        uint8_t* out = yuyv.ptr<uint8_t>(y);
        for (int x = 0; x < bgr.cols; x += 2, in += 6, out += 4) {
            out[0] = luma(in[0], in[1], in[2]);
            out[2] = luma(in[3], in[4], in[5]);
            const int b2 = in[0] + in[3], g2 = in[1] + in[4], r2 = in[2] + in[5];
            out[1] = blueDifference(b2, g2, r2);
            out[3] = redDifference(b2, g2, r2);
        }
    }
}

}  // namespace analogies

// BGR to YUYV (packed 4:2:2: Y0 U Y1 V for each pair of pixels), the pixel format the virtual
// camera writes. BT.601 limited range (Y 16-235, U and V 16-240), as the y4m pipes write: the
// matrix that OpenCV's COLOR_YUV2BGR_YUYV, libyuv (Chrome, WebRTC) and FFmpeg assume for YUYV
// that says no other.
#pragma once
#include <cstddef>
#include <opencv2/core.hpp>

namespace analogies {

// `bgr`: 8-bit BGR of even width. `yuyv` becomes `bgr.rows` rows of `bytes_per_line` bytes
// (CV_8UC1, at least 2 * width; the padding is zero). A pair's U and V are of its two pixels'
// mean.
void bgrToYuyv(const cv::Mat& bgr, cv::Mat& yuyv, size_t bytes_per_line);

}  // namespace analogies

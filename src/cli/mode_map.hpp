// The per-pixel search mode as colours: copy green, shortcut yellow, full search red, first
// frame blue (the same palette as the live app's overlay).
#pragma once
#include <opencv2/core.hpp>

namespace analogies::cli {

cv::Mat modeMapImage(const cv::Mat& modes);  // CV_8U PixelMode -> BGR 8-bit

}  // namespace analogies::cli

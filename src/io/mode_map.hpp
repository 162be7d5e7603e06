// The per-pixel search mode as colours, one palette for the files (`video --save-modes`) and
// the live window's overlay: first frame blue, full search red, shortcut yellow, copy green.
#pragma once
#include <array>
#include <opencv2/core.hpp>

#include "engine/level_synthesis.hpp"

namespace analogies {

// Indexed by PixelMode; BGR, as OpenCV's images.
// clang-format off
inline const std::array<cv::Vec3b, kPixelModes> kPixelModeColoursBgr = {{
    {200, 80, 0},   // first frame: blue
    {40, 40, 220},  // full: red
    {0, 210, 230},  // shortcut: yellow
    {60, 190, 60},  // copy: green
}};
// clang-format on

cv::Mat modeMapImage(const cv::Mat& modes);  // CV_8U PixelMode -> BGR 8-bit

}  // namespace analogies

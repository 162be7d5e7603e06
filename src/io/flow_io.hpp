// Middlebury .flo optical flow files: "PIEH" tag, int32 width and height, then (u, v) float32 pairs.
#pragma once
#include <opencv2/core.hpp>
#include <string>

namespace analogies {

// CV_32FC2 (u, v); components with |value| > 1e9 mark unknown flow. Throws IoError.
cv::Mat readFlo(const std::string& path);

}  // namespace analogies

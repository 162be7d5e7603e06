// Filters with a known definition, to make example pairs A' = f(A) and references f(B).
#pragma once
#include <opencv2/core.hpp>

namespace analogies {

cv::Mat gaussianBlur(const cv::Mat& bgr);   // sigma 2
cv::Mat emboss(const cv::Mat& bgr);         // 3x3 directional emboss around mid-grey
cv::Mat posterize(const cv::Mat& bgr);      // 4 levels per channel
cv::Mat stylization(const cv::Mat& bgr);    // cv::stylization, default settings

}  // namespace analogies

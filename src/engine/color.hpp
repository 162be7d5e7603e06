// NTSC YIQ conversion and luminance remapping (Hertzmann et al. 2001, section 3.4).
#pragma once
#include <opencv2/core.hpp>

namespace analogies {

// BGR 8-bit -> YIQ float (Y on the 0-255 scale, I and Q in the same units).
cv::Mat bgrToYiq(const cv::Mat& bgr8);
// YIQ float -> BGR 8-bit, saturated.
cv::Mat yiqToBgr(const cv::Mat& yiq);

struct LumaStats {
    double mean = 0.0;
    double stddev = 1.0;
};

LumaStats measureLuma(const cv::Mat& y);

// Y <- (sigma_to / sigma_from) (Y - mu_from) + mu_to
cv::Mat remapLuma(const cv::Mat& y, const LumaStats& from, const LumaStats& to);

}  // namespace analogies

// NTSC YIQ conversion and luminance remapping (Hertzmann et al. 2001, section 3.4).
#pragma once
#include <opencv2/core.hpp>

namespace analogies {

// BGR 8-bit -> YIQ float (Y on the 0-255 scale, I and Q in the same units).
cv::Mat bgrToYiq(const cv::Mat& bgr8);
// YIQ float -> BGR 8-bit, saturated.
cv::Mat yiqToBgr(const cv::Mat& yiq);
// Y alone (CV_32F, 0-255) of a BGR 8-bit image.
cv::Mat luminance(const cv::Mat& bgr8);

struct LumaStats {
    double mean = 0.0;
    double stddev = 1.0;
};

LumaStats measureLuma(const cv::Mat& y);

// Y <- gain Y + offset, with gain = sigma_to / sigma_from and offset = mu_to - gain mu_from (gain 1
// where either sigma is near 0: a flat image is shifted, not collapsed or blown up), and back.
struct LumaMap {
    double gain = 1.0, offset = 0.0;
    static LumaMap between(const LumaStats& from, const LumaStats& to);
    LumaMap inverse() const { return {1.0 / gain, -offset / gain}; }
    cv::Mat apply(const cv::Mat& y) const;  // CV_32F out
    void apply(const cv::Mat& y, cv::Mat& out) const;  // into out's buffer where it fits
};

inline cv::Mat remapLuma(const cv::Mat& y, const LumaStats& from, const LumaStats& to) {
    return LumaMap::between(from, to).apply(y);
}

}  // namespace analogies

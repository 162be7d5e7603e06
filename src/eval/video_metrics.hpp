// Temporal measures of docs/QUALITY.md: flicker on static pixels, and warping error along a
// reference optical flow that is not the product's own (OpenCV DIS).
#pragma once
#include <opencv2/core.hpp>
#include <vector>

namespace analogies {

struct Flicker {
    double mean_change = 0.0;  // mean |Y'_t - Y'_t-1| of the output over static pixels; NaN where none is
    long static_pixels = 0;    // summed over all frame pairs
};

// Static pixels: input luminance, 3x3 box-blurred, changes by less than 2 (0-255) over the
// whole 3x3 neighbourhood. input and output: BGR 8-bit frames, one size, one count.
Flicker staticFlicker(const std::vector<cv::Mat>& input, const std::vector<cv::Mat>& output);

// The smallest frame side ReferenceFlow takes (OpenCV's DIS fails on 11x11 frames; 12x12 is the
// smallest square it takes).
constexpr int kMinFlowSide_px = 12;

// Backward DIS flow (medium preset) t -> t-1 on the input, kept where the forward-backward
// check passes; computed once per clip and used to score any stylisation of it.
class ReferenceFlow {
public:
    explicit ReferenceFlow(const std::vector<cv::Mat>& input);

    // Mean |Y_t(x) - Y_t-1(x + f(x))| over the valid pixels (luminance, bilinear); NaN where none is.
    double warpingError(const std::vector<cv::Mat>& frames) const;
    double validShare() const;  // share of pixels that pass the check

private:
    std::vector<cv::Mat> map_x_, map_y_;  // x + f(x) per frame t >= 1 (CV_32F)
    std::vector<cv::Mat> valid_;          // CV_8U
};

}  // namespace analogies

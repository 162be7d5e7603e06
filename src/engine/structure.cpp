#include "engine/structure.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace analogies {

LocalTone::LocalTone(const cv::Mat& y, double mean, bool flat) {
    CV_Assert(y.type() == CV_32F);
    using G = StructureGuide;
    const int long_side = std::max(y.cols, y.rows);
    cv::Mat base, detailed = y;
    cv::GaussianBlur(y, base, cv::Size(), G::kToneBaseScale * long_side);
    if (flat) {
        detailed = cv::Mat();
        // A window of one sigma each side, not OpenCV's 1.5: it costs 40 % as much (5.5 -> 3.2 ms at
        // 320x240) and woodblock's faces and texture hold (docs/DEPARTURES.md, "Flat").
        const double sigma_px = G::kFlatSpaceScale * long_side;
        cv::bilateralFilter(y, detailed, 2 * cvRound(sigma_px) + 1, G::kFlatRange, sigma_px, cv::BORDER_REPLICATE);
    }
    offset_ = (G::kToneBaseKept - G::kToneDetailGain) * base + (1.0 - G::kToneBaseKept) * mean;
    toned_ = G::kToneDetailGain * detailed + offset_;
}

cv::Mat LocalTone::invert(const cv::Mat& toned) const {
    CV_Assert(toned.size() == offset_.size() && toned.type() == CV_32F);
    return (toned - offset_) * (1.0 / StructureGuide::kToneDetailGain);
}

void kappaShare(const cv::Mat& unfiltered, cv::Mat& share) {
    CV_Assert(unfiltered.type() == CV_32F);
    cv::Mat gx, gy, magnitude;
    // Sobel's 3x3 sums 8 differences of one pixel: scaled by 1/8 it is grey levels a pixel.
    cv::Sobel(unfiltered, gx, CV_32F, 1, 0, 3, 0.125, 0.0, cv::BORDER_REPLICATE);
    cv::Sobel(unfiltered, gy, CV_32F, 0, 1, 3, 0.125, 0.0, cv::BORDER_REPLICATE);
    cv::magnitude(gx, gy, magnitude);
    cv::GaussianBlur(magnitude, magnitude, cv::Size(), 1.0, 0.0, cv::BORDER_REPLICATE);
    magnitude *= 1.0f / StructureGuide::kEdgeScale;
    cv::Mat squared = magnitude.mul(magnitude) + 1.0f;
    cv::divide(1.0, squared, share);
}

}  // namespace analogies

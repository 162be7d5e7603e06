#include "engine/structure.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace analogies {
namespace {

// A Gaussian of sigma tens of pixels as a blur of the image at 1/k of its size, k about sigma / 8,
// and back up bilinearly: averaging k x k blocks adds k^2/12 of variance and the bilinear way back
// k^2/6, so the small blur's sigma makes up the rest. Against the full-size kernel (257 taps at
// 640x480: 17 ms, 0.3 ms so) it is within 0.1 grey levels inside and 1.3 at the border, where
// the small image reflects about its cell's edge (BORDER_REFLECT, as near as it comes to the full
// kernel's reflection about the border pixel's centre).
cv::Mat wideGaussianBlur(const cv::Mat& y, double sigma_px) {
    const int k = std::max(1, static_cast<int>(std::lround(sigma_px / 8.0)));
    if (k == 1) {
        cv::Mat out;
        cv::GaussianBlur(y, out, cv::Size(), sigma_px);
        return out;
    }
    cv::Mat small, out;
    cv::resize(y, small, cv::Size((y.cols + k - 1) / k, (y.rows + k - 1) / k), 0.0, 0.0, cv::INTER_AREA);
    const double small_sigma = std::sqrt(sigma_px * sigma_px - k * k / 4.0) / k;  // k <= sigma / 4
    cv::GaussianBlur(small, small, cv::Size(), small_sigma, 0.0, cv::BORDER_REFLECT);
    cv::resize(small, out, y.size(), 0.0, 0.0, cv::INTER_LINEAR);
    return out;
}

}  // namespace

LocalTone::LocalTone(const cv::Mat& y, double mean, bool flat) {
    CV_Assert(y.type() == CV_32F);
    using G = StructureGuide;
    const int long_side = std::max(y.cols, y.rows);
    const cv::Mat base = wideGaussianBlur(y, G::kToneBaseScale * long_side);
    cv::Mat detailed = y;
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
    const int w = unfiltered.cols, h = unfiltered.rows;
    share.create(h, w, CV_32F);
    // In one pass into share's own buffer: OpenCV's Sobel, magnitude and arithmetic made five
    // planes a level, 7 ms of a 640x480 frame, most of it the kernel handing them new pages.
    for (int y = 0; y < h; ++y) {
        const float* up = unfiltered.ptr<float>(std::max(y - 1, 0));
        const float* mid = unfiltered.ptr<float>(y);
        const float* down = unfiltered.ptr<float>(std::min(y + 1, h - 1));
        float* magnitude = share.ptr<float>(y);
        // Sobel's 3x3 sums 8 differences of one pixel: scaled by 1/8 it is grey levels a pixel.
        auto gradient = [&](int left, int x, int right) {
            const float gx = (up[right] - up[left]) + 2.0f * (mid[right] - mid[left]) + (down[right] - down[left]);
            const float gy = (down[left] - up[left]) + 2.0f * (down[x] - up[x]) + (down[right] - up[right]);
            return 0.125f * std::sqrt(gx * gx + gy * gy);
        };
        magnitude[0] = gradient(0, 0, std::min(1, w - 1));
        for (int x = 1; x < w - 1; ++x) magnitude[x] = gradient(x - 1, x, x + 1);
        if (w > 1) magnitude[w - 1] = gradient(w - 2, w - 1, w - 1);
    }
    cv::GaussianBlur(share, share, cv::Size(), 1.0, 0.0, cv::BORDER_REPLICATE);
    const float inverse_scale = 1.0f / StructureGuide::kEdgeScale;
    for (int y = 0; y < h; ++y) {
        float* row = share.ptr<float>(y);
        for (int x = 0; x < w; ++x) {
            const float edge = row[x] * inverse_scale;
            row[x] = 1.0f / (1.0f + edge * edge);
        }
    }
}

}  // namespace analogies

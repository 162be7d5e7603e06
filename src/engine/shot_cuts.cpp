#include "engine/shot_cuts.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "engine/color.hpp"

namespace analogies {
namespace {

constexpr int kWorkingWidth_px = 64;
constexpr int kHueBins = 16;
constexpr size_t kRecentFrames = 10;
// Below this mean chroma (grey levels) a frame's hues are noise, and its colours are not compared.
constexpr double kGreyChroma = 4.0;
// Below this root mean square gradient (grey levels a pixel) a frame is flat: black, a fade's end.
constexpr double kFlatGradient = 0.5;
// At or above this root mean square gradient a frame is no fade's dim last frame before black.
constexpr double kSharpGradient = 4.0;
constexpr double kSobelGain = 8.0;  // the 3x3 Sobel of a unit slope
// The recent median is raised to this: still footage differs from frame to frame by its noise
// alone, and a picture's small change there is no cut.
constexpr float kStillDistance = 0.1f;

// Hue histogram weighted by chroma, summing to 1; empty for a grey frame. Hue is what neither a
// light's gain nor an added grey changes.
cv::Mat hueHistogram(const cv::Mat& small_bgr) {
    cv::Mat hsv;
    cv::cvtColor(small_bgr, hsv, cv::COLOR_BGR2HSV);  // H 0-179
    cv::Mat histogram = cv::Mat::zeros(1, kHueBins, CV_64F);
    double total = 0.0;
    for (int y = 0; y < small_bgr.rows; ++y) {
        const cv::Vec3b* bgr = small_bgr.ptr<cv::Vec3b>(y);
        const cv::Vec3b* h = hsv.ptr<cv::Vec3b>(y);
        for (int x = 0; x < small_bgr.cols; ++x) {
            const int chroma =
                std::max({bgr[x][0], bgr[x][1], bgr[x][2]}) - std::min({bgr[x][0], bgr[x][1], bgr[x][2]});
            histogram.at<double>(h[x][0] * kHueBins / 180) += chroma;
            total += chroma;
        }
    }
    if (total < kGreyChroma * small_bgr.total()) return {};
    return histogram / total;
}

// 1 - ZNCC of the two frames' gradient fields, the current one moved back by `shift` and both
// read where they overlap; 0 where both are flat, 1 where one is.
float structureDistance(const cv::Mat& gx0, const cv::Mat& gy0, const cv::Mat& gx1, const cv::Mat& gy1,
                        cv::Point2d shift) {
    const cv::Mat back = (cv::Mat_<double>(2, 3) << 1, 0, shift.x, 0, 1, shift.y);
    cv::Mat gx, gy;
    cv::warpAffine(gx1, gx, back, gx1.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP);
    cv::warpAffine(gy1, gy, back, gy1.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP);
    const int mx = static_cast<int>(std::ceil(std::abs(shift.x))) + 1,
              my = static_cast<int>(std::ceil(std::abs(shift.y))) + 1;
    if (gx.cols - 2 * mx < 8 || gx.rows - 2 * my < 8) return 1.0f;
    const cv::Rect overlap(mx, my, gx.cols - 2 * mx, gx.rows - 2 * my);
    const cv::Mat a[] = {gx0(overlap), gy0(overlap)}, b[] = {gx(overlap), gy(overlap)};
    double ab = 0.0, aa = 0.0, bb = 0.0;
    for (int c = 0; c < 2; ++c) {
        ab += a[c].dot(b[c]);
        aa += a[c].dot(a[c]);
        bb += b[c].dot(b[c]);
    }
    const double flat = overlap.area() * std::pow(kSobelGain * kFlatGradient, 2);
    if (aa < flat && bb < flat) return 0.0f;
    if (aa < flat || bb < flat) return 1.0f;
    return static_cast<float>(1.0 - std::max(0.0, ab / std::sqrt(aa * bb)));
}

// Root mean square gradient (grey levels a pixel) of a frame's Sobel gradients.
double gradientRms(const cv::Mat& gx, const cv::Mat& gy) {
    return std::sqrt((gx.dot(gx) + gy.dot(gy)) / static_cast<double>(gx.total())) / kSobelGain;
}

// The structure distance where one frame or both are flat, which phase correlation cannot align:
// 0 where both are; else how sharp the other is, 1 for a cut to or from black and less for a
// fade, whose frames next to black are dim.
float flatDistance(double rms0, double rms1) {
    if (rms0 < kFlatGradient && rms1 < kFlatGradient) return 0.0f;
    return static_cast<float>(std::min(1.0, std::max(rms0, rms1) / kSharpGradient));
}

float colourDistance(const cv::Mat& h0, const cv::Mat& h1) {
    if (h0.empty() || h1.empty()) return 0.0f;
    return static_cast<float>(0.5 * cv::norm(h0, h1, cv::NORM_L1));
}

float median(std::vector<float> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
}

}  // namespace

void ShotCutDetector::reset() {
    previous_y_.release();
    recent_.clear();
    last_score_ = 0.0f;
}

bool ShotCutDetector::startsShot(const cv::Mat& frame) {
    CV_Assert(frame.type() == CV_8UC3);
    const cv::Size small_size(kWorkingWidth_px,
                              std::max(8, cvRound(double(kWorkingWidth_px) * frame.rows / frame.cols)));
    cv::Mat small;
    cv::resize(frame, small, small_size, 0, 0, cv::INTER_AREA);
    const cv::Mat y = luminance(small);
    // Smoothed first: at this size a fine texture's gradients alias as the camera moves.
    cv::Mat smooth, gx, gy;
    cv::GaussianBlur(y, smooth, cv::Size(), 1.0);
    cv::Sobel(smooth, gx, CV_32F, 1, 0);
    cv::Sobel(smooth, gy, CV_32F, 0, 1);
    const cv::Mat hue = hueHistogram(small);
    const double rms = gradientRms(gx, gy);
    last_score_ = 0.0f;
    bool cut = false;
    if (!previous_y_.empty() && frame.size() == frame_size_) {
        float structure = flatDistance(previous_rms_, rms);
        if (previous_rms_ >= kFlatGradient && rms >= kFlatGradient) {
            // Phase correlation: unmoved by a light's gain or offset, as it whitens the spectra.
            const cv::Point2d shift = cv::phaseCorrelate(previous_y_, y);
            structure = structureDistance(previous_gx_, previous_gy_, gx, gy, shift);
        }
        const float distance = 0.5f * (structure + colourDistance(previous_hue_, hue));
        const float reference =
            std::max(kStillDistance, recent_.empty() ? 0.0f : median({recent_.begin(), recent_.end()}));
        last_score_ = distance / reference;
        cut = last_score_ >= params_.threshold;
        // A cut's distance is kept too: in footage whose every frame differs as much, the
        // median rises to it after one frame.
        recent_.push_back(distance);
        if (recent_.size() > kRecentFrames) recent_.pop_front();
    } else {
        recent_.clear();
    }
    frame_size_ = frame.size();
    previous_y_ = y;
    previous_gx_ = gx;
    previous_gy_ = gy;
    previous_hue_ = hue;
    previous_rms_ = rms;
    return cut;
}

}  // namespace analogies

#include "engine/label_map.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "engine/color.hpp"

namespace analogies {
namespace {

// Luminance with detail below about 1 % of the image's short side smoothed away.
cv::Mat smoothLuma(const cv::Mat& image) {
    cv::Mat y = luminance(image);
    const double sigma = std::max(1.0, std::min(image.cols, image.rows) / 120.0);
    cv::GaussianBlur(y, y, cv::Size(), sigma);
    return y;
}

}  // namespace

int LabelClasses::classOfGrey(int grey_level) const {
    int best = 0;
    for (int k = 1; k < count(); ++k)
        if (std::abs(grey(k) - grey_level) < std::abs(grey(best) - grey_level)) best = k;
    return best;
}

LabelClasses LabelClasses::readingGreys(int classes) {
    LabelClasses reading;
    for (int k = 1; k < classes; ++k) reading.thresholds.push_back(static_cast<float>(k));
    return reading;
}

LabelClasses fitLabelClasses(const cv::Mat& image, int classes) {
    CV_Assert(image.type() == CV_8UC3 && classes >= 2 && classes <= 16);
    const cv::Mat y = smoothLuma(image);
    std::vector<float> values(y.begin<float>(), y.end<float>());
    std::sort(values.begin(), values.end());
    LabelClasses fitted;
    for (int k = 1; k < classes; ++k) fitted.thresholds.push_back(values[values.size() * k / classes]);
    return fitted;
}

double offLabelShare(const cv::Mat& image, const LabelClasses& classes) {
    CV_Assert(image.type() == CV_8UC3);
    long off = 0;
    for (auto it = image.begin<cv::Vec3b>(); it != image.end<cv::Vec3b>(); ++it) {
        const cv::Vec3b p = *it;
        off += p[0] != p[1] || p[1] != p[2] || classes.grey(classes.classOfGrey(p[0])) != p[0];
    }
    return image.total() ? static_cast<double>(off) / image.total() : 0.0;
}

cv::Mat labelMap(const cv::Mat& image, const LabelClasses& classes) {
    CV_Assert(image.type() == CV_8UC3);
    const cv::Mat y = smoothLuma(image);
    cv::Mat grey(y.size(), CV_8U);
    for (int r = 0; r < y.rows; ++r) {
        const float* in = y.ptr<float>(r);
        uchar* out = grey.ptr<uchar>(r);
        for (int c = 0; c < y.cols; ++c) {
            const auto k = std::upper_bound(classes.thresholds.begin(), classes.thresholds.end(), in[c]) -
                           classes.thresholds.begin();
            out[c] = static_cast<uchar>(classes.grey(static_cast<int>(k)));
        }
    }
    cv::medianBlur(grey, grey, 5);  // no specks of one class inside another
    cv::Mat bgr;
    cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
    return bgr;
}

cv::Mat LabelInput::labelled(const cv::Mat& frame) {
    // A label map drawn with these classes' greys has next to no other pixel (a lossy copy a few).
    constexpr double kLabelMapOffShare = 0.05;
    if (!decided_) {
        fitted_.reset();
        if (offLabelShare(frame, LabelClasses::readingGreys(classes_)) >= kLabelMapOffShare)
            fitted_ = fitLabelClasses(frame, classes_);
        decided_ = true;
    }
    return fitted_ ? labelMap(frame, *fitted_) : frame;
}

}  // namespace analogies

#include "eval/known_filters.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

namespace analogies {

cv::Mat gaussianBlur(const cv::Mat& bgr) {
    cv::Mat out;
    cv::GaussianBlur(bgr, out, cv::Size(0, 0), 2.0, 2.0, cv::BORDER_REPLICATE);
    return out;
}

cv::Mat emboss(const cv::Mat& bgr) {
    const cv::Matx33f kernel(-1, -1, 0, -1, 0, 1, 0, 1, 1);
    cv::Mat out;
    cv::filter2D(bgr, out, CV_8U, kernel, cv::Point(-1, -1), 128.0, cv::BORDER_REPLICATE);
    return out;
}

cv::Mat posterize(const cv::Mat& bgr) {
    cv::Mat lut(1, 256, CV_8U);
    for (int v = 0; v < 256; ++v) lut.at<uchar>(v) = static_cast<uchar>((v / 64) * 64 + 32);
    cv::Mat out;
    cv::LUT(bgr, lut, out);
    return out;
}

cv::Mat stylization(const cv::Mat& bgr) {
    cv::Mat out;
    cv::stylization(bgr, out);
    return out;
}

}  // namespace analogies

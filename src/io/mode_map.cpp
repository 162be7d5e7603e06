#include "io/mode_map.hpp"

namespace analogies {

cv::Mat modeMapImage(const cv::Mat& modes) {
    cv::Mat image(modes.size(), CV_8UC3);
    for (int y = 0; y < modes.rows; ++y)
        for (int x = 0; x < modes.cols; ++x) image.at<cv::Vec3b>(y, x) = kPixelModeColoursBgr[modes.at<uchar>(y, x)];
    return image;
}

}  // namespace analogies

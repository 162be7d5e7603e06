#include "cli/mode_map.hpp"

#include "engine/level_synthesis.hpp"

namespace analogies::cli {

cv::Mat modeMapImage(const cv::Mat& modes) {
    static const cv::Vec3b kColours[kPixelModes] = {
        {200, 80, 0},   // first frame: blue
        {40, 40, 220},  // full: red
        {0, 210, 230},  // shortcut: yellow
        {60, 190, 60},  // copy: green
    };
    cv::Mat image(modes.size(), CV_8UC3);
    for (int y = 0; y < modes.rows; ++y)
        for (int x = 0; x < modes.cols; ++x) image.at<cv::Vec3b>(y, x) = kColours[modes.at<uchar>(y, x)];
    return image;
}

}  // namespace analogies::cli

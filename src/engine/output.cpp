#include "engine/output.hpp"

#include <opencv2/imgproc.hpp>

#include "engine/color.hpp"

namespace analogies {

cv::Mat composeOutput(const StyleModel& model, const cv::Mat& source_map, const cv::Mat& b_bgr,
                      const cv::Mat& b_filtered_y, ColorMode mode) {
    if (mode == ColorMode::Luminance) {
        cv::Mat yiq = bgrToYiq(b_bgr);
        cv::insertChannel(b_filtered_y, yiq, 0);
        return yiqToBgr(yiq);
    }
    const cv::Mat& colour = model.filteredColour();
    cv::Mat out(source_map.size(), CV_8UC3);
    for (int y = 0; y < out.rows; ++y)
        for (int x = 0; x < out.cols; ++x) {
            const int s = source_map.at<int>(y, x);
            out.at<cv::Vec3b>(y, x) = colour.at<cv::Vec3b>(s / colour.cols, s % colour.cols);
        }
    return out;
}

cv::Mat sourceMapToXY(const cv::Mat& source_map, int source_width) {
    cv::Mat xy(source_map.size(), CV_32SC2);
    for (int y = 0; y < xy.rows; ++y)
        for (int x = 0; x < xy.cols; ++x) {
            const int s = source_map.at<int>(y, x);
            xy.at<cv::Vec2i>(y, x) = {s % source_width, s / source_width};
        }
    return xy;
}

}  // namespace analogies

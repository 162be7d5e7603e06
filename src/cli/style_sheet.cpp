#include "cli/style_sheet.hpp"

#include <opencv2/imgproc.hpp>

namespace analogies::cli {

void StyleSheet::addColumn(const std::string& caption, const std::vector<cv::Mat>& pictures) {
    CV_Assert(!pictures.empty());
    cv::Mat column;
    cv::vconcat(pictures, column);
    cv::Mat titled(column.rows + 24, column.cols, CV_8UC3, cv::Scalar(255, 255, 255));
    column.copyTo(titled(cv::Rect(0, 24, column.cols, column.rows)));
    cv::putText(titled, caption, {6, 17}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    columns_.push_back(titled);
}

cv::Mat StyleSheet::image() const {
    cv::Mat sheet;
    if (!columns_.empty()) cv::hconcat(columns_, sheet);
    return sheet;
}

}  // namespace analogies::cli

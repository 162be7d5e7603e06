#include "cli/contact_sheet.hpp"

#include <opencv2/imgproc.hpp>
#include <string>

namespace analogies::cli {

ContactSheet::ContactSheet(int rows, int every) : rows_(rows), every_(std::max(1, every)) {}

void ContactSheet::offer(int frame_index, const cv::Mat& input, const cv::Mat& output) {
    if (frame_index % every_ != 0 || static_cast<int>(kept_.size()) >= rows_) return;
    cv::Mat row;
    cv::hconcat(input, output, row);
    cv::putText(row, "frame " + std::to_string(frame_index), {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    cv::putText(row, "frame " + std::to_string(frame_index), {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    kept_.push_back(row);
}

cv::Mat ContactSheet::image() const {
    cv::Mat sheet;
    if (!kept_.empty()) cv::vconcat(kept_, sheet);
    return sheet;
}

}  // namespace analogies::cli

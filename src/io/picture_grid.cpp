#include "io/picture_grid.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace analogies {

namespace {

constexpr int kCaptionBand_px = 24;

// Dark text with a light outline: readable on any picture.
void writeCaption(cv::Mat& image, const std::string& text) {
    const cv::Point origin(6, 17);
    cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

}  // namespace

cv::Mat pictureGrid(const std::vector<PictureColumn>& columns, const std::vector<std::string>& row_captions) {
    std::vector<cv::Mat> titled_columns;
    for (size_t c = 0; c < columns.size(); ++c) {
        CV_Assert(columns[c].pictures.size() == row_captions.size() && !row_captions.empty());
        std::vector<cv::Mat> rows;
        for (size_t r = 0; r < row_captions.size(); ++r) {
            rows.push_back(columns[c].pictures[r].clone());
            if (c == 0) writeCaption(rows.back(), row_captions[r]);
        }
        cv::Mat column;
        cv::vconcat(rows, column);
        cv::Mat titled(column.rows + kCaptionBand_px, column.cols, CV_8UC3, cv::Scalar(255, 255, 255));
        column.copyTo(titled(cv::Rect(0, kCaptionBand_px, column.cols, column.rows)));
        writeCaption(titled, columns[c].caption);
        titled_columns.push_back(titled);
    }
    cv::Mat grid;
    if (!titled_columns.empty()) cv::hconcat(titled_columns, grid);
    return grid;
}

ContactSheet::ContactSheet(int rows, int every) : rows_(rows), every_(std::max(1, every)) {}

void ContactSheet::offer(int frame_index, const cv::Mat& input, const cv::Mat& output) {
    if (frame_index % every_ != 0 || static_cast<int>(frames_.size()) >= rows_) return;
    inputs_.pictures.push_back(input.clone());
    outputs_.pictures.push_back(output.clone());
    frames_.push_back("frame " + std::to_string(frame_index));
}

cv::Mat ContactSheet::image() const { return frames_.empty() ? cv::Mat() : pictureGrid({inputs_, outputs_}, frames_); }

}  // namespace analogies

// A style sheet: the same frames of one clip through every style, one column per style (the
// input first) and one row per frame, each picture captioned, as one image.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace analogies::cli {

class StyleSheet {
public:
    // A column: its caption and its pictures, one per row, all of one size.
    void addColumn(const std::string& caption, const std::vector<cv::Mat>& pictures);
    cv::Mat image() const;  // empty before any column

private:
    std::vector<cv::Mat> columns_;
};

}  // namespace analogies::cli

// Pictures laid out as one image to look at: the contact sheet of `video --contact-sheet` and
// the style sheet of `styles --sheet`.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace analogies {

// A column of a grid: its caption and its pictures, one per row, all BGR 8-bit of one size.
struct PictureColumn {
    std::string caption;
    std::vector<cv::Mat> pictures;
};

// The columns side by side, each under its caption, and each row's caption written on the
// row's first picture. Every column has a picture for every row caption.
cv::Mat pictureGrid(const std::vector<PictureColumn>& columns, const std::vector<std::string>& row_captions);

// A few frames of a clip, input beside output, one row per frame.
class ContactSheet {
public:
    // Keeps frames 0, every, 2 * every, ... up to `rows` of them.
    ContactSheet(int rows, int every);
    void offer(int frame_index, const cv::Mat& input, const cv::Mat& output);
    cv::Mat image() const;  // empty before any frame

private:
    int rows_, every_;
    PictureColumn inputs_{"input", {}}, outputs_{"output", {}};
    std::vector<std::string> frames_;
};

}  // namespace analogies

// A contact sheet: a few frames of a clip, input beside output, one row per frame, as one image.
#pragma once
#include <opencv2/core.hpp>
#include <vector>

namespace analogies::cli {

class ContactSheet {
public:
    // Keeps frames 0, every, 2 * every, ... up to `rows` of them.
    ContactSheet(int rows, int every);
    void offer(int frame_index, const cv::Mat& input, const cv::Mat& output);
    cv::Mat image() const;  // empty before any frame

private:
    int rows_, every_;
    std::vector<cv::Mat> kept_;
};

}  // namespace analogies::cli

// Frames of one size and type kept by index in a file with no name, in the folder for temporary
// files (TMPDIR, else /tmp): the clip's frames that keyframes read out of order, which need not fit
// in memory. The file goes with the process, however it ends.
#pragma once
#include <opencv2/core.hpp>
#include <string>

#include "engine/keyframes.hpp"

namespace analogies {

class FrameSpool : public FrameStore {
public:
    // `what` names the frames in errors ("the clip's frames"). Throws IoError where the file
    // cannot be made.
    FrameSpool(cv::Size size, int type, std::string what);
    ~FrameSpool() override;
    FrameSpool(const FrameSpool&) = delete;
    FrameSpool& operator=(const FrameSpool&) = delete;

    // Throws DiskFullError where the folder's device is full, IoError for another failure.
    void put(int index, const cv::Mat& frame) override;
    cv::Mat get(int index) override;  // a frame put before; throws IoError where it cannot be read

private:
    std::string folder_, what_;
    int fd_ = -1;
    cv::Size size_;
    int type_;
    size_t frame_bytes_;
};

}  // namespace analogies

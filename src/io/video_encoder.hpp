// A container file written through FFmpeg's libraries: H.264 in .mp4, lossless
// FFV1 in .mkv and .avi, with the input's pixel shape and colour tags. Every
// write is checked: where the device fills up (or the file reaches ulimit -f),
// the room a DiskReserve kept back finishes the file, and it plays with every
// frame that was written.
#pragma once
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "io/video_tags.hpp"

namespace analogies {

class VideoEncoder {
public:
    // Writes to `file` (which exists, empty), in the container its extension
    // names; `name` is the output's name, for messages. Throws IoError, or
    // DiskFullError where the device has not the room to finish even a short
    // file.
    VideoEncoder(const std::string& file, const std::string& name, cv::Size size, double fps, const VideoTags& tags);
    ~VideoEncoder();
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    // Encodes a BGR 8-bit frame. Throws DiskFullError once the output can take no
    // more: that frame and those before it are still finished by finish(). Throws
    // IoError where a write failed outright (the file cannot be finished then).
    void write(const cv::Mat& bgr);
    // Writes the encoder's last frames and the container's index. Throws IoError.
    void finish();
    long frames() const;  // given to write(), and in the file once finish() returns

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace analogies

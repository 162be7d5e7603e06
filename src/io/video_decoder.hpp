// A video file's frames through FFmpeg's own libraries: those of its largest video stream,
// upright (the stream's display matrix applied, as a phone's portrait clip asks), as BGR 8-bit.
// One open of the file gives the frames, their times and what the file holds beside them.
#pragma once
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "io/video_tags.hpp"

namespace analogies {

class VideoDecoder {
public:
    // Throws IoError, naming `path`, where FFmpeg cannot read the file or finds no video stream
    // in it that it can decode.
    explicit VideoDecoder(const std::string& path);
    ~VideoDecoder();
    VideoDecoder(const VideoDecoder&) = delete;
    VideoDecoder& operator=(const VideoDecoder&) = delete;

    // The next frame; false at the end of the stream. Packets that do not decode are passed
    // over (a damaged stretch) and counted.
    bool read(cv::Mat& bgr);

    const VideoFile& file() const;
    // The stream's mean rate, or a rate guessed from its timing; 0 where there is neither.
    double fps() const;
    // The stream's frames as the container counts them, else as its duration and rate give them;
    // 0 where neither is known.
    int claimedFrames() const;
    // When the frame last read is due, in ms from the stream's start; 0 where it has no time.
    double timestampMs() const;
    // The packets that did not decode since the last call.
    int takeUndecodedPackets();

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace analogies

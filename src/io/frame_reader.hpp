// Where VideoReader's frames come from: one kind of input each, behind one interface, as the
// writer's FrameSink is for outputs. A video file through FFmpeg's libraries, an image sequence
// (frames/%04d.png), or a y4m stream (a .y4m file, or "-": stdin).
#pragma once
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/video_tags.hpp"

namespace analogies {

class FrameReader {
public:
    virtual ~FrameReader() = default;
    // The next frame as BGR 8-bit; false at the end.
    virtual bool read(cv::Mat& frame) = 0;
    // When the frame last read is due, in ms from the stream's start; none where the input has
    // no timestamps (its frames are regular by definition).
    virtual std::optional<double> timestampMs() const { return std::nullopt; }
    virtual double fps() const = 0;  // 0 where the input gives none
    // The frame count the input's header gives (an estimate for some formats); 0 if none.
    virtual int claimedFrames() const { return 0; }
    // The pixel shape and colour tags, and what a video file holds beside the frames.
    virtual const VideoFile& file() const { return no_file_; }

    // What was left out since the last call, a line each, for the caller to say.
    std::vector<std::string> takeNotes();

protected:
    std::vector<std::string> notes_;

private:
    VideoFile no_file_;
};

// Whether `path` names one still image, what readImage reads: not an image sequence's pattern and
// not a video. A GIF counts as a video, whose frames openFrameReader reads.
bool isStillImage(const std::string& path);

// The reader `path` names (see VideoReader). Throws IoError naming the file for one that is
// missing, empty, or of no kind it reads. `stop` is asked while a pipe is silent.
std::unique_ptr<FrameReader> openFrameReader(const std::string& path, std::function<bool()> stop);

}  // namespace analogies

// Where a VideoWriter's frames go: a container file through FFmpeg's encoders, a y4m
// stream (a .y4m file, or stdout for a pipe), or a numbered image sequence. Each file output is
// written under a name of its own (a partial file or folder beside the output) until finish()
// puts the result under the name asked for; one destroyed without finish() removes what it
// wrote. Stdout has no partial name: what was sent stays sent.
#pragma once
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "io/disk_reserve.hpp"
#include "io/output_names.hpp"
#include "io/video_tags.hpp"

namespace analogies {

class FrameSink {
public:
    virtual ~FrameSink() = default;
    // Throws DiskFullError where the output can take no more (the disk is full, or the file
    // reached ulimit -f): finish() still completes it with every whole frame before.
    virtual void write(const cv::Mat& bgr) = 0;
    // Completes the output and gives it its name; returns how many frames it holds. Throws
    // IoError.
    virtual int finish() = 0;
    // finish() adds the audio streams of `source` (containers only: the others have no audio).
    virtual void keepAudioOf(const std::string& /*source*/) {}
    // What finish() left out of the audio, a line each.
    virtual std::vector<std::string> takeNotes() { return {}; }
};

// `path` is the output's name: "-" for stdout, a .y4m file, an image sequence pattern
// (out/%05d.png, numbered from 1), or a container (.mp4, .mkv, .avi), that checkVideoWritable
// has passed; containers and y4m carry `tags`. Throws IoError.
// `stop` is asked while a stream's reader takes nothing (y4m.hpp's Y4mWriter).
std::unique_ptr<FrameSink> openFrameSink(const std::string& path, cv::Size size, double fps, const VideoTags& tags,
                                         std::function<bool()> stop = {});

}  // namespace analogies

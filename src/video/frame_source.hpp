// Where live frames come from: a camera through OpenCV's V4L2 backend, or a file replayed at its
// own frame rate (looping by default) through the same interface, so that replay tests exercise
// the path a camera uses.
#pragma once
#include <chrono>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "io/video_io.hpp"
#include "video/camera_modes.hpp"

namespace analogies {

struct SourceSpec {
    std::string camera;         // an index ("0") or a device path ("/dev/video2"); empty for a file
    CameraRequest camera_mode;  // cameras: the size, rate and format to capture at (empty: its own)
    std::string file;           // a video file, an image-sequence pattern, or "-": y4m from stdin
    bool loop = true;           // files: start again at the end
    bool paced = true;          // files: deliver at the file's frame rate (false: as fast as read)
};

class FrameSource {
public:
    virtual ~FrameSource() = default;
    // The next frame (BGR 8-bit); false when the source has ended or failed.
    virtual bool read(cv::Mat& frame) = 0;
    virtual double fps() const = 0;
    virtual cv::Size frameSize() const = 0;        // of the first frame
    virtual VideoTags tags() const { return {}; }  // a file's pixel shape and colour tags
    virtual std::string describe() const = 0;
    // From another thread: a read that waits on a silent pipe returns false soon after.
    virtual void interrupt() {}
    // What a file's reader left out since the last call (VideoReader::takeNotes: a stream cut
    // mid-frame, a damaged stretch), a line each, each said once however often the file loops.
    virtual std::vector<std::string> takeNotes() { return {}; }
};

// Throws IoError with a one-line message (missing or busy camera, unreadable file).
std::unique_ptr<FrameSource> openSource(const SourceSpec& spec);

// The V4L2 devices that open, as "path: WIDTHxHEIGHT" (what it gives by default), each followed by
// the modes it lists ("  YUYV 640x480 at 30, 15 fps").
std::vector<std::string> listCameras();

}  // namespace analogies

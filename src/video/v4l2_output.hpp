// Where the virtual camera's frames go: a V4L2 output device (v4l2loopback), negotiated with
// VIDIOC_QUERYCAP and VIDIOC_S_FMT (video/v4l2_output_format.hpp), or a regular file or a FIFO,
// which take the same raw YUYV frames through the same write path without any ioctl (tests, or
// a pipe to another program). The target is opened non-blocking: a FIFO with no reader fails at
// once instead of hanging the run, and a write into a full FIFO can be given up.
#pragma once
#include <functional>
#include <linux/videodev2.h>
#include <opencv2/core.hpp>
#include <string>

namespace analogies {

class V4l2Output {
public:
    // Opens `path` for frames of `size` (even width). Throws IoError in one line naming it: no
    // such file, a folder, a FIFO with no reader, a device that is no V4L2 output device, a
    // format the driver changed.
    V4l2Output(const std::string& path, cv::Size size);
    ~V4l2Output();
    V4l2Output(const V4l2Output&) = delete;
    V4l2Output& operator=(const V4l2Output&) = delete;

    // One BGR 8-bit frame (another size is scaled to the negotiated one) as one YUYV image of
    // the driver's sizeimage. While the target takes no more, waits as long as `keep_waiting`
    // says so, and returns false where it gave up. Throws IoError where the target fails: a
    // reader that closed the pipe (EPIPE), a device that went away (ENODEV).
    bool write(const cv::Mat& bgr, const std::function<bool()>& keep_waiting);

    const std::string& path() const { return path_; }
    cv::Size size() const;

private:
    void negotiate();  // a character device: VIDIOC_QUERYCAP, VIDIOC_S_FMT

    std::string path_;
    int fd_ = -1;
    v4l2_format format_{};
    cv::Mat image_;  // one frame as written: sizeimage bytes, the padding past the rows zero
    cv::Mat rows_;   // its rows of bytesperline, over image_'s bytes
    cv::Mat scaled_;
};

}  // namespace analogies

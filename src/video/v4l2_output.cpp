#include "video/v4l2_output.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <opencv2/imgproc.hpp>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/image_io.hpp"
#include "video/v4l2_output_format.hpp"
#include "video/yuyv.hpp"

namespace analogies {
namespace {

constexpr int kPollMs = 100;  // between looks at keep_waiting while the target is full

std::string reason(int error) {
    switch (error) {
        case EPIPE:
            return "the reader closed the pipe";
        case ENODEV:
        case ENXIO:
            return "the device went away";
        default:
            return std::strerror(error);
    }
}

IoError notAnOutputDevice(const std::string& path) {
    return IoError(path + ": not a V4L2 output device (is v4l2loopback loaded? see README)");
}

int openTarget(const std::string& path, const struct stat& st) {
    if (S_ISDIR(st.st_mode)) throw IoError(path + ": is a folder, not a V4L2 output device");
    int flags = O_NONBLOCK | O_CLOEXEC;
    if (S_ISCHR(st.st_mode))
        flags |= O_RDWR;
    else if (S_ISFIFO(st.st_mode))
        flags |= O_WRONLY;
    else if (S_ISREG(st.st_mode))
        flags |= O_WRONLY | O_TRUNC;
    else
        throw notAnOutputDevice(path);
    const int fd = ::open(path.c_str(), flags);
    if (fd >= 0) return fd;
    if (errno == ENXIO && S_ISFIFO(st.st_mode))
        throw IoError(path + ": a FIFO with no reader (start the reader first)");
    throw IoError(path + ": cannot be opened for writing: " + std::strerror(errno));
}

}  // namespace

V4l2Output::V4l2Output(const std::string& path, cv::Size size) : path_(path) {
    format_ = yuyvOutputFormat(path, size);
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw IoError(path + ": " + std::strerror(errno));
    fd_ = openTarget(path, st);
    try {
        if (S_ISCHR(st.st_mode)) negotiate();
    } catch (const IoError&) {
        ::close(fd_);
        throw;
    }
    const v4l2_pix_format& pix = format_.fmt.pix;
    image_ = cv::Mat(1, static_cast<int>(pix.sizeimage), CV_8UC1, cv::Scalar(0));
    rows_ = cv::Mat(static_cast<int>(pix.height), static_cast<int>(pix.bytesperline), CV_8UC1, image_.data);
}

V4l2Output::~V4l2Output() { ::close(fd_); }

void V4l2Output::negotiate() {
    v4l2_capability capability{};
    if (::ioctl(fd_, VIDIOC_QUERYCAP, &capability) != 0) throw notAnOutputDevice(path_);
    const uint32_t caps =
        (capability.capabilities & V4L2_CAP_DEVICE_CAPS) ? capability.device_caps : capability.capabilities;
    // With exclusive_caps=1, v4l2loopback shows capture only once another program writes to it.
    const bool loopback = std::strcmp(reinterpret_cast<const char*>(capability.driver), "v4l2 loopback") == 0;
    if (!(caps & V4L2_CAP_VIDEO_OUTPUT) && loopback)
        throw IoError(path_ +
                      ": this v4l2loopback device takes no output now (is another program writing to it? "
                      "with exclusive_caps=1 it then shows as a capture device only)");
    if (!(caps & V4L2_CAP_VIDEO_OUTPUT)) throw notAnOutputDevice(path_);
    if (!(caps & V4L2_CAP_READWRITE))
        throw IoError(path_ + ": a V4L2 output device that takes no write() (streaming I/O only)");
    const v4l2_format asked = format_;
    if (::ioctl(fd_, VIDIOC_S_FMT, &format_) != 0)
        throw IoError(path_ + ": the driver refused " + describeFormat(asked.fmt.pix) +
                      " (VIDIOC_S_FMT: " + std::strerror(errno) + ")");
    checkDriverFormat(path_, asked, format_);
}

cv::Size V4l2Output::size() const {
    return {static_cast<int>(format_.fmt.pix.width), static_cast<int>(format_.fmt.pix.height)};
}

bool V4l2Output::write(const cv::Mat& bgr, const std::function<bool()>& keep_waiting) {
    const cv::Mat* frame = &bgr;
    if (bgr.size() != size()) {
        cv::resize(bgr, scaled_, size(), 0, 0, cv::INTER_AREA);
        frame = &scaled_;
    }
    bgrToYuyv(*frame, rows_, format_.fmt.pix.bytesperline);  // into image_: same shape, no new buffer
    const uint8_t* data = image_.data;
    size_t left = image_.total();
    while (left > 0) {
        const ssize_t n = ::write(fd_, data, left);
        if (n > 0) {
            data += n;
            left -= static_cast<size_t>(n);
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && errno != EAGAIN) throw IoError(path_ + ": " + reason(errno));
        if (!keep_waiting()) return false;
        pollfd target{fd_, POLLOUT, 0};
        ::poll(&target, 1, kPollMs);
    }
    return true;
}

}  // namespace analogies

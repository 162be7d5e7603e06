#include "video/camera_modes.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>
#include <unistd.h>

namespace analogies {
namespace {

std::string fourccText(unsigned int fourcc) {
    std::string text;
    for (int i = 0; i < 4; ++i) text += static_cast<char>((fourcc >> (8 * i)) & 0xff);
    return text;
}

int retryIoctl(int fd, unsigned long request, void* argument) {
    int result = 0;
    do {
        result = ioctl(fd, request, argument);
    } while (result < 0 && errno == EINTR);
    return result;
}

std::vector<double> discreteRates(int fd, unsigned int pixel_format, cv::Size size) {
    std::vector<double> rates;
    v4l2_frmivalenum interval{};
    interval.pixel_format = pixel_format;
    interval.width = static_cast<unsigned int>(size.width);
    interval.height = static_cast<unsigned int>(size.height);
    for (interval.index = 0; retryIoctl(fd, VIDIOC_ENUM_FRAMEINTERVALS, &interval) == 0; ++interval.index)
        if (interval.type == V4L2_FRMIVAL_TYPE_DISCRETE && interval.discrete.numerator > 0)
            rates.push_back(static_cast<double>(interval.discrete.denominator) / interval.discrete.numerator);
    std::sort(rates.rbegin(), rates.rend());
    return rates;
}

std::string formatRate(double fps) {
    char text[16];
    std::snprintf(text, sizeof text, std::abs(fps - std::round(fps)) < 0.01 ? "%.0f" : "%.2f", fps);
    return text;
}

}  // namespace

std::vector<CameraMode> listCameraModes(const std::string& device) {
    std::vector<CameraMode> modes;
    const int fd = open(device.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return modes;
    v4l2_fmtdesc format{};
    format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    for (format.index = 0; retryIoctl(fd, VIDIOC_ENUM_FMT, &format) == 0; ++format.index) {
        v4l2_frmsizeenum size{};
        size.pixel_format = format.pixelformat;
        for (size.index = 0; retryIoctl(fd, VIDIOC_ENUM_FRAMESIZES, &size) == 0; ++size.index) {
            if (size.type != V4L2_FRMSIZE_TYPE_DISCRETE) break;
            const cv::Size frame(static_cast<int>(size.discrete.width), static_cast<int>(size.discrete.height));
            modes.push_back({fourccText(format.pixelformat), frame, discreteRates(fd, format.pixelformat, frame)});
        }
    }
    close(fd);
    return modes;
}

std::vector<std::string> describeCameraModes(const std::vector<CameraMode>& modes) {
    std::vector<std::string> lines;
    for (const CameraMode& mode : modes) {
        std::string line = mode.format + " " + std::to_string(mode.size.width) + "x" + std::to_string(mode.size.height);
        for (size_t i = 0; i < mode.fps.size(); ++i) line += (i == 0 ? " at " : ", ") + formatRate(mode.fps[i]);
        if (!mode.fps.empty()) line += " fps";
        lines.push_back(line);
    }
    return lines;
}

std::string cameraModeMismatch(const std::string& device, const CameraRequest& asked, cv::Size size, double fps,
                               const std::string& format) {
    std::vector<std::string> differences;
    if (asked.size.area() > 0 && asked.size != size)
        differences.push_back(std::to_string(size.width) + "x" + std::to_string(size.height) + ", not " +
                              std::to_string(asked.size.width) + "x" + std::to_string(asked.size.height));
    if (asked.fps > 0.0 && std::abs(asked.fps - fps) > 1.0)
        differences.push_back(formatRate(fps) + " fps, not " + formatRate(asked.fps));
    if (!asked.format.empty() && asked.format != format) differences.push_back(format + ", not " + asked.format);
    if (differences.empty()) return {};
    std::string line = "camera " + device + " gives ";
    for (size_t i = 0; i < differences.size(); ++i) line += (i ? "; " : "") + differences[i];
    return line + " (the modes it takes: analogies live --list-cameras)";
}

}  // namespace analogies

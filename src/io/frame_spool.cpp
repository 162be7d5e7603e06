#include "io/frame_spool.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <unistd.h>

#include "io/disk_reserve.hpp"
#include "io/partial_file.hpp"

namespace analogies {

FrameSpool::FrameSpool(cv::Size size, int type, std::string what)
    : what_(std::move(what)), size_(size), type_(type), frame_bytes_(size.area() * CV_ELEM_SIZE(type)) {
    std::error_code ec;
    folder_ = std::filesystem::temp_directory_path(ec).string();
    // Not /tmp instead: the folder asked for may be the one with the room.
    if (ec)
        throw IoError("TMPDIR " + std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "") +
                      ": no such folder, where " + what_ + " would be kept (set TMPDIR to a folder with room)");
    fd_ = openNamelessFile((std::filesystem::path(folder_) / "analogies-frames.raw").string());
    if (fd_ < 0)
        throw fileError(folder_, "cannot keep " + what_ + " there (" + std::strerror(errno) +
                                     "): set TMPDIR to a folder that takes files");
}

FrameSpool::~FrameSpool() {
    if (fd_ >= 0) close(fd_);
}

void FrameSpool::put(int index, const cv::Mat& frame) {
    CV_Assert(frame.size() == size_ && frame.type() == type_ && frame.isContinuous());
    const off_t at = static_cast<off_t>(index) * static_cast<off_t>(frame_bytes_);
    for (size_t done = 0; done < frame_bytes_;) {
        const ssize_t wrote = pwrite(fd_, frame.data + done, frame_bytes_ - done, at + static_cast<off_t>(done));
        if (wrote < 0 && errno == EINTR) continue;
        if (wrote < 0 && (errno == ENOSPC || errno == EDQUOT || errno == EFBIG)) {
            char problem[200];
            std::snprintf(problem, sizeof problem,
                          "the disk is full: %s take %.0f KiB a frame there (set TMPDIR to a folder with room)",
                          what_.c_str(), frame_bytes_ / 1024.0);
            throw DiskFullError(fileError(folder_, problem).what());
        }
        if (wrote <= 0) throw fileError(folder_, "cannot keep " + what_ + " there: " + std::strerror(errno));
        done += static_cast<size_t>(wrote);
    }
}

cv::Mat FrameSpool::get(int index) {
    cv::Mat frame(size_, type_);
    const off_t at = static_cast<off_t>(index) * static_cast<off_t>(frame_bytes_);
    for (size_t done = 0; done < frame_bytes_;) {
        const ssize_t read = pread(fd_, frame.data + done, frame_bytes_ - done, at + static_cast<off_t>(done));
        if (read < 0 && errno == EINTR) continue;
        if (read <= 0)
            throw fileError(folder_,
                            "cannot read back " + what_ + ": " + (read < 0 ? std::strerror(errno) : "cut short"));
        done += static_cast<size_t>(read);
    }
    return frame;
}

}  // namespace analogies

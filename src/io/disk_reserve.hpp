// Room kept back on the output's device so that a file can still be finished
// after the disk fills: an encoder's last frames, a container's index. The room
// is held by a file that is unlinked as soon as it is made, so that it never
// outlives the process, even one killed with SIGKILL; release() gives the room
// back to the output.
#pragma once
#include <cstdint>
#include <string>

#include "io/image_io.hpp"

namespace analogies {

// The output can take no more frames: its device is full, or the file reached
// the size limit (ulimit -f). The frames written before it are kept.
class DiskFullError : public IoError {
public:
    using IoError::IoError;
};

// The largest file this process may write (ulimit -f), or the largest value
// where there is no limit.
std::uintmax_t fileSizeLimitBytes();

class DiskReserve {
public:
    // Holds `bytes` on the device of `path`'s folder. Throws DiskFullError where
    // the device has not that much room, IoError for any other failure.
    DiskReserve(const std::string& path, std::uintmax_t bytes);
    ~DiskReserve();
    DiskReserve(const DiskReserve&) = delete;
    DiskReserve& operator=(const DiskReserve&) = delete;

    // Holds `bytes` in all (no more than the file size limit); false (holding
    // what it held) where the device has not the room. Nothing to do where it
    // holds that already.
    bool grow(std::uintmax_t bytes);
    void release();
    bool released() const { return fd_ < 0; }
    std::uintmax_t bytes() const { return bytes_; }

private:
    int fd_ = -1;
    std::uintmax_t bytes_ = 0;
};

}  // namespace analogies

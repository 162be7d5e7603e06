#include "io/disk_reserve.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <limits>
#include <sys/resource.h>
#include <unistd.h>

#include "io/partial_file.hpp"

namespace analogies {
std::uintmax_t fileSizeLimitBytes() {
    rlimit limit{};
    if (getrlimit(RLIMIT_FSIZE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY)
        return std::numeric_limits<std::uintmax_t>::max();
    return limit.rlim_cur;
}

DiskReserve::DiskReserve(const std::string& path, std::uintmax_t bytes) {
    fd_ = openNamelessFile(path);
    if (fd_ < 0) throw fileError(path, std::string("could not be created: ") + std::strerror(errno));
    if (!grow(bytes)) {
        const std::uintmax_t available = availableBytes(path);
        release();
        char problem[160];
        std::snprintf(problem, sizeof problem,
                      "the disk is nearly full (%.1f MiB left; %.1f MiB is kept to "
                      "finish the file)",
                      mib(available), mib(bytes));
        throw DiskFullError(fileError(path, problem).what());
    }
}

DiskReserve::~DiskReserve() { release(); }

bool DiskReserve::grow(std::uintmax_t bytes) {
    // Each file has the size limit to itself: the reserve needs no more than it.
    bytes = std::min(bytes, fileSizeLimitBytes());
    if (fd_ < 0 || bytes <= bytes_) return fd_ >= 0;
    // posix_fallocate writes zeros where the file system cannot allocate without
    // them.
    if (posix_fallocate(fd_, 0, static_cast<off_t>(bytes)) != 0) return false;
    bytes_ = bytes;
    return true;
}

void DiskReserve::release() {
    if (fd_ < 0) return;
    close(fd_);
    fd_ = -1;
}

}  // namespace analogies

#include "io/output_names.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <unistd.h>

#include "io/image_io.hpp"
#include "io/image_sequence.hpp"
#include "io/partial_file.hpp"

namespace analogies {
namespace fs = std::filesystem;

SinkKind sinkKind(const std::string& path) {
    if (path == "-") return SinkKind::Stdout;
    if (lowerExtension(path) == ".y4m") return SinkKind::Y4mFile;
    if (isSequencePattern(path)) return SinkKind::ImageSequence;
    return SinkKind::Container;
}

cv::Size evenSizeWithLongSide(cv::Size size, int long_side_px) {
    const double scale = static_cast<double>(long_side_px) / std::max(size.width, size.height);
    const auto even = [&](int side) { return std::max(2, 2 * static_cast<int>(std::lround(side * scale / 2))); };
    return {even(size.width), even(size.height)};
}

bool knownContainer(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".mp4" || ext == ".mkv" || ext == ".avi";
}

void checkVideoWritable(const std::string& path) {
    switch (sinkKind(path)) {
        case SinkKind::Stdout:
            return;
        case SinkKind::ImageSequence: {
            const std::string problem = outputPatternProblem(fs::path(path).filename().string());
            if (!problem.empty()) throw fileError(path, problem);
            checkImageWritable(path);
            return;
        }
        case SinkKind::Y4mFile:
            break;
        case SinkKind::Container:
            if (!knownContainer(path))
                throw fileError(path,
                                "unknown video format (use .mp4 for H.264, .mkv or .avi for lossless FFV1, .y4m, "
                                "- for y4m to stdout, or a sequence such as out/%05d.png)");
            break;
    }
    checkFolderWritable(path);
    checkPartialName(path);
}

int stdoutForFrames() {
    static const int fd = [] {
        if (isatty(STDOUT_FILENO))
            throw IoError(
                "-o -: stdout is a terminal; send the stream into a program (| ffmpeg -f yuv4mpegpipe -i - ...)");
        std::fflush(stdout);
        const int saved = fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
        if (saved < 0) throw IoError(std::string("stdout: cannot be used for frames: ") + std::strerror(errno));
        // With stderr closed, stdout goes nowhere rather than into the stream.
        if (dup2(STDERR_FILENO, STDOUT_FILENO) < 0) {
            const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
            if (null >= 0) dup2(null, STDOUT_FILENO), close(null);
        }
        return saved;
    }();
    return fd;
}

}  // namespace analogies

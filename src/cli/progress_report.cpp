#include "cli/progress_report.hpp"

#include <cerrno>
#include <cstring>
#include <cstdio>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/output_names.hpp"
#include "io/image_io.hpp"

namespace analogies::cli {

constexpr auto kReportPeriod = std::chrono::milliseconds(500);  // ffmpeg's -stats_period

void addProgressOption(ArgParser& parser) {
    parser.file("--progress", "pipe:N|FILE|-", "key=value progress blocks for scripts, as ffmpeg's -progress "
                                              "(pipe:2 is stderr, - or pipe:1 stdout; a FILE is written as it goes)",
                Dash::Stdio);
}

std::string progressFile(const ArgParser& parser) {
    const std::string target = parser.text("--progress");
    return target.rfind("pipe:", 0) == 0 || target == "-" ? "" : target;
}

bool progressOnStdout(const ArgParser& parser) {
    return parser.text("--progress") == "-" || parser.text("--progress") == "pipe:1";
}

namespace {

bool framesOnStdout(const ArgParser& parser) {
    return (parser.declares("-o") && parser.text("-o") == "-") ||
           (parser.declares("--record") && parser.text("--record") == "-");
}

}  // namespace

ProgressReport::ProgressReport(const ArgParser& parser) : last_(std::chrono::steady_clock::now() - kReportPeriod) {
    if (!parser.has("--progress")) return;
    target_ = parser.text("--progress");
    const std::string target = target_ == "-" ? "pipe:1" : target_;  // stdout, as for ffmpeg's -progress -
    if (target.rfind("pipe:", 0) == 0) {
        const std::string number = target.substr(5);
        long fd = -1;
        if (!parseWhole(number, fd) || fd < 0 || fd > 9999)
            throw UsageError("--progress " + target_ + ": pipe: takes a file descriptor's number (pipe:2 is stderr)");
        fd_ = static_cast<int>(fd);
        if (fd_ == 1 && framesOnStdout(parser))
            throw UsageError("--progress " + target_ + ": stdout carries the frames (-o -); use pipe:2 or a file");
        if (fcntl(fd_, F_GETFD) < 0)
            throw UsageError("--progress " + target_ + ": descriptor " + number + " is not open");
    } else {
        // Without a reader a FIFO would hold the run in open(): refused instead (ENXIO).
        fd_ = open(target.c_str(), O_WRONLY | O_CREAT | O_NONBLOCK | O_CLOEXEC, 0666);
        struct stat kind {};
        if (fd_ < 0 && errno == ENXIO && stat(target.c_str(), &kind) == 0 && S_ISFIFO(kind.st_mode))
            throw UsageError("--progress " + target + ": a FIFO with no reader");
        if (fd_ < 0 && errno == ENXIO)
            throw UsageError("--progress " + target + ": a device that cannot be opened now (" + std::strerror(ENXIO) +
                             "; /dev/tty: this run has no terminal)");
        if (fd_ < 0) throw IoError(target + ": could not be created: " + std::strerror(errno));
        owns_fd_ = true;
        fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
        struct stat st {};
        if (fstat(fd_, &st) == 0 && S_ISREG(st.st_mode) && ftruncate(fd_, 0) != 0) {
            const std::string reason = std::strerror(errno);
            close(fd_);
            throw IoError(target + ": could not be written: " + reason);
        }
    }
    struct stat mine {}, frames {};
    if (framesOnStdout(parser) && fstat(fd_, &mine) == 0 && fstat(stdoutForFrames(), &frames) == 0 &&
        mine.st_dev == frames.st_dev && mine.st_ino == frames.st_ino) {
        if (owns_fd_) close(fd_);
        throw UsageError("--progress " + target + " is the stream the frames go to (-o -); use pipe:2 or a file");
    }
}

ProgressReport::~ProgressReport() {
    if (owns_fd_) close(fd_);
}

void ProgressReport::write(const ProgressFields& fields, bool end) {
    if (end || std::chrono::steady_clock::now() - last_ >= kReportPeriod) send(fields, end);
}

void ProgressReport::writeNow(const ProgressFields& fields) { send(fields, false); }

void ProgressReport::send(const ProgressFields& fields, bool end) {
    if (fd_ < 0) return;
    last_ = std::chrono::steady_clock::now();
    std::string block;
    for (const auto& [key, value] : fields) block += key + "=" + value + "\n";
    block += end ? "progress=end\n" : "progress=continue\n";
    // One write per block, so that a reader never sees half of one; a reader that has gone
    // costs the run nothing.
    if (::write(fd_, block.data(), block.size()) < 0) {
        std::fprintf(stderr, "\n--progress %s: %s: no more progress is reported\n", target_.c_str(), std::strerror(errno));
        if (owns_fd_) close(fd_);
        fd_ = -1;
        owns_fd_ = false;
    }
}

}  // namespace analogies::cli

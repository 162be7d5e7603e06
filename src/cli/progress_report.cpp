#include "cli/progress_report.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include "io/image_io.hpp"

namespace analogies::cli {

constexpr auto kReportPeriod = std::chrono::milliseconds(500);  // ffmpeg's -stats_period

void addProgressOption(ArgParser& parser) {
    parser.option("--progress", "pipe:N|FILE", "key=value progress blocks for scripts, as ffmpeg's -progress "
                                               "(pipe:2 is stderr; a FILE is written as it goes)");
}

std::string progressFile(const ArgParser& parser) {
    const std::string target = parser.text("--progress");
    return target.rfind("pipe:", 0) == 0 ? "" : target;
}

ProgressReport::ProgressReport(const ArgParser& parser) : last_(std::chrono::steady_clock::now() - kReportPeriod) {
    if (!parser.has("--progress")) return;
    const std::string target = parser.text("--progress");
    if (target.rfind("pipe:", 0) == 0) {
        const std::string number = target.substr(5);
        if (number.empty() || number.size() > 4 || number.find_first_not_of("0123456789") != std::string::npos)
            throw UsageError("--progress " + target + ": pipe: takes a file descriptor's number (pipe:2 is stderr)");
        fd_ = std::stoi(number);
        if (fd_ == 1 && parser.text("-o") == "-")
            throw UsageError("--progress pipe:1: stdout carries the frames (-o -); use pipe:2 or a file");
        if (fcntl(fd_, F_GETFD) < 0)
            throw UsageError("--progress " + target + ": descriptor " + number + " is not open");
        return;
    }
    fd_ = open(target.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) throw IoError(target + ": could not be created: " + std::strerror(errno));
    owns_fd_ = true;
}

ProgressReport::~ProgressReport() {
    if (owns_fd_) close(fd_);
}

void ProgressReport::write(const ProgressFields& fields, bool end) {
    const auto now = std::chrono::steady_clock::now();
    if (fd_ < 0 || (!end && now - last_ < kReportPeriod)) return;
    last_ = now;
    std::string block;
    for (const auto& [key, value] : fields) block += key + "=" + value + "\n";
    block += end ? "progress=end\n" : "progress=continue\n";
    // One write per block, so that a reader never sees half of one; a reader that has gone
    // costs the run nothing.
    if (::write(fd_, block.data(), block.size()) < 0) {
        if (owns_fd_) close(fd_);
        fd_ = -1;
        owns_fd_ = false;
    }
}

}  // namespace analogies::cli

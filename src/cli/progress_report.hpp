// Machine-readable progress for scripts, in the form of ffmpeg's `-progress`: blocks of
// key=value lines, each ended by progress=continue, the last by progress=end, written every
// half second to a descriptor (--progress pipe:2) or a file (--progress FILE, written as it
// goes, for another program to follow).
#pragma once
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "cli/args.hpp"

namespace analogies::cli {

using ProgressFields = std::vector<std::pair<std::string, std::string>>;

// --progress pipe:N|FILE
void addProgressOption(ArgParser& parser);
// The file --progress names, for the checks of what a command writes; empty for a pipe.
std::string progressFile(const ArgParser& parser);
// Whether --progress writes to stdout (- or pipe:1).
bool progressOnStdout(const ArgParser& parser);

class ProgressReport {
public:
    // From --progress; reports nothing where it is not given. Throws UsageError for a descriptor
    // that is not open, or stdout while it carries the frames (-o -); IoError for a file that
    // cannot be created.
    explicit ProgressReport(const ArgParser& parser);
    ~ProgressReport();
    ProgressReport(const ProgressReport&) = delete;
    ProgressReport& operator=(const ProgressReport&) = delete;

    // A block, at most every half second; `end` writes the last one whatever the time.
    void write(const ProgressFields& fields, bool end = false);
    // A block whatever the time: an event a script must not miss (a shot cut).
    void writeNow(const ProgressFields& fields);

private:
    void send(const ProgressFields& fields, bool end);

    std::string target_;
    int fd_ = -1;
    bool owns_fd_ = false;
    std::chrono::steady_clock::time_point last_;
};

}  // namespace analogies::cli

// Progress on stderr for long runs: frames done, rate, and a caller's note. On a terminal, one
// line redrawn in place a few times a second; elsewhere (a log, a pipe) a plain line every few
// seconds, so that a log holds no carriage returns. With a ProgressReport, the same figures go
// to scripts as key=value blocks.
#pragma once
#include <chrono>
#include <string>

#include "cli/progress_report.hpp"

namespace analogies::cli {

class ProgressLine {
public:
    // total: expected frames, or <= 0 when unknown (a header's count may lie: shown with '~').
    ProgressLine(std::string label, int total, ProgressReport* report = nullptr);
    // Redraws at most 5 times a second; `fields` go to the report beside frame, fps and time, at
    // most every half second, or at once for an `event` (a shot cut), which a script must not miss.
    void update(int done, const std::string& note, const ProgressFields& fields = {}, bool event = false);
    void finish(int done, const std::string& note, const ProgressFields& fields = {});

private:
    void draw(int done, const std::string& note);
    void report(int done, const ProgressFields& fields, bool end, bool event = false);

    std::string label_;
    int total_;
    ProgressReport* report_;
    bool terminal_;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace analogies::cli

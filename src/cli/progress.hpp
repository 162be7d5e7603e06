// Progress on stderr for long runs: frames done, rate, and a caller's note. On a terminal, one
// line redrawn in place a few times a second; elsewhere (a log, a pipe) a plain line every few
// seconds, so that a log holds no carriage returns.
#pragma once
#include <chrono>
#include <string>

namespace analogies::cli {

class ProgressLine {
public:
    // total: expected frames, or <= 0 when unknown (a header's count may lie: shown with '~').
    ProgressLine(std::string label, int total);
    void update(int done, const std::string& note);  // redraws at most 5 times a second
    void finish(int done, const std::string& note);

private:
    void draw(int done, const std::string& note);

    std::string label_;
    int total_;
    bool terminal_;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace analogies::cli

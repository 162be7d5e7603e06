#include "cli/progress.hpp"

#include <cstdio>
#include <unistd.h>

#include "cli/printable.hpp"

namespace analogies::cli {

using Clock = std::chrono::steady_clock;

ProgressLine::ProgressLine(std::string label, int total, ProgressReport* report)
    : label_(std::move(label)), total_(total), report_(report), terminal_(isatty(fileno(stderr)) == 1), start_(Clock::now()),
      last_draw_(start_) {}

void ProgressLine::update(int done, const std::string& note, const ProgressFields& fields, bool event) {
    report(done, fields, false, event);
    const auto now = Clock::now();
    if (now - last_draw_ < (terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(5000))) return;
    last_draw_ = now;
    draw(done, note);
}

void ProgressLine::finish(int done, const std::string& note, const ProgressFields& fields) {
    report(done, fields, true);
    draw(done, note);
    if (terminal_) std::fputc('\n', stderr);
}

void ProgressLine::report(int done, const ProgressFields& fields, bool end, bool event) {
    if (!report_) return;
    const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    char fps[32], elapsed[32];
    std::snprintf(fps, sizeof fps, "%.2f", seconds > 0 ? done / seconds : 0.0);
    std::snprintf(elapsed, sizeof elapsed, "%.3f", seconds);
    ProgressFields all{{"frame", std::to_string(done)}};
    if (total_ > 0) all.emplace_back("total_frames", std::to_string(total_));
    all.emplace_back("fps", fps);
    all.emplace_back("elapsed_s", elapsed);
    all.insert(all.end(), fields.begin(), fields.end());
    if (event) report_->writeNow(all);
    else report_->write(all, end);
}

void ProgressLine::draw(int done, const std::string& note) {
    const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    const double fps = seconds > 0 ? done / seconds : 0.0;
    constexpr int kWidth = 24;
    std::string bar(kWidth, ' ');
    if (total_ > 0)
        for (int i = 0; i < kWidth && i * total_ < done * kWidth; ++i) bar[i] = '=';
    const std::string count = total_ > 0 ? std::to_string(done) + "/~" + std::to_string(total_) : std::to_string(done);
    std::fprintf(stderr, terminal_ ? "\r%s [%s] %s frames, %.1f fps  %s   " : "%s [%s] %s frames, %.1f fps  %s\n",
                 label_.c_str(), bar.c_str(), count.c_str(), fps, printable(note).c_str());
    std::fflush(stderr);
}

}  // namespace analogies::cli

// analogies bench compare: two builds' `bench video`, run in turn on one machine, so that a
// speed change is judged against the noise of the same minutes.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "cli/bench_baseline.hpp"
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/summary.hpp"
#include "io/image_io.hpp"

extern char** environ;

namespace analogies::cli {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> splitWords(const std::string& text) {
    std::istringstream words(text);
    std::vector<std::string> out;
    for (std::string w; words >> w;) out.push_back(w);
    return out;
}

// One `bench video` of `executable`, its output to /dev/null, its figures through a baseline file.
BenchBaseline benchOnce(const std::string& executable, const std::vector<std::string>& bench_args,
                        const std::string& figures) {
    std::vector<std::string> words = {executable, "bench", "video"};
    words.insert(words.end(), bench_args.begin(), bench_args.end());
    for (const char* w : {"--independent-frames", "0", "--save-baseline"}) words.emplace_back(w);
    words.push_back(figures);
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    std::error_code ec;
    fs::remove(figures, ec);  // a run that writes none must not read the last one's
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, executable.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) throw IoError(executable + ": cannot be run: " + std::strerror(spawned));
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw IoError(executable + ": bench video failed (run it alone to see why: " + executable + " bench video ...)");
    return readBenchBaseline(figures);
}

std::string row(const std::string& name, const Summary& s, double first_ms) {
    char tail[64];
    std::snprintf(tail, sizeof tail, " %10.1f", first_ms);
    return summaryRow(name, s) + tail;
}

}  // namespace

int benchCompare(const std::vector<std::string>& args) {
    ArgParser parser("analogies bench compare --old BUILD --new BUILD [--rounds N] [--bench \"OPTIONS\"]",
                     "Runs `bench video` of two builds in turn (old, new, new, old, ...: drift in the machine's\n"
                     "speed falls on both), and prints each build's median frame time over the rounds with the\n"
                     "min and max of the rounds' medians (the noise), and the ratio new / old.");
    parser.file("--old", "BUILD", "the analogies executable to compare against", Dash::Refused)
        .file("--new", "BUILD", "the analogies executable under test", Dash::Refused)
        .option("--rounds", "N", "runs of each, 1-100 (default 5)")
        .option("--bench", "\"OPTIONS\"", "options for bench video, in one argument (default: its defaults)");
    if (!parser.parse(args)) return 0;
    const std::string builds[2] = {parser.required("--old"), parser.required("--new")};
    for (const std::string& build : builds)
        if (access(build.c_str(), X_OK) != 0) throw UsageError(build + ": not an executable");
    const int rounds = parser.integer("--rounds", 5, 1, 100);
    const std::vector<std::string> bench_args = splitWords(parser.text("--bench"));
    const std::string figures = (fs::temp_directory_path() / ("analogies-compare-" + std::to_string(getpid()) + ".txt")).string();

    struct RemoveFigures {
        std::string path;
        ~RemoveFigures() {
            std::error_code ec;
            fs::remove(path, ec);
        }
    } remove_figures{figures};
    std::vector<double> medians[2], firsts[2], ratios;
    for (int r = 0; r < rounds; ++r) {
        double round_median[2] = {0.0, 0.0};
        for (int i = 0; i < 2; ++i) {
            const int b = r % 2 == 0 ? i : 1 - i;
            std::fprintf(stderr, "\rround %d/%d: %s   ", r + 1, rounds, b == 0 ? "old" : "new");
            const BenchBaseline run = benchOnce(builds[b], bench_args, figures);
            round_median[b] = run.number("median_ms");
            medians[b].push_back(round_median[b]);
            firsts[b].push_back(run.number("first_frame_ms"));
        }
        ratios.push_back(round_median[1] / round_median[0]);
    }
    std::fprintf(stderr, "\n");
    std::printf("bench compare: %d rounds each, in turn, of bench video %s\n", rounds, parser.text("--bench").c_str());
    std::printf("%s %10s\n", summaryHeader("ms").c_str(), "first ms");
    const Summary old_s = summarize(medians[0]), new_s = summarize(medians[1]), ratio = summarize(ratios);
    std::printf("%s\n", row("old " + builds[0], old_s, summarize(firsts[0]).median).c_str());
    std::printf("%s\n", row("new " + builds[1], new_s, summarize(firsts[1]).median).c_str());
    std::printf("new / old: %.3fx the time (per round: median %.3f, min %.3f, max %.3f); the old build's rounds "
                "spread %.1f %% (the noise)\n",
                new_s.median / old_s.median, ratio.median, ratio.min, ratio.max,
                100.0 * (old_s.max - old_s.min) / old_s.median);
    return 0;
}

}  // namespace analogies::cli

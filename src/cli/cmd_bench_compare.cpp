// analogies bench compare: two builds' `bench video`, run in turn on one machine, so that a
// speed change is judged against the noise of the same minutes.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <spawn.h>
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

// Words as a shell splits them: blanks separate, '...' is literal, "..." is literal but for
// \" \\ \$ \`, and \ outside quotes takes the next character as it is.
std::vector<std::string> shellWords(const std::string& option, const std::string& text) {
    std::vector<std::string> words;
    std::string word;
    bool in_word = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == ' ' || c == '\t' || c == '\n') {
            if (in_word) words.push_back(word);
            word.clear();
            in_word = false;
            continue;
        }
        in_word = true;
        if (c == '\'') {
            const size_t end = text.find('\'', i + 1);
            if (end == std::string::npos) throw UsageError(option + ": a ' without its closing ' in '" + text + "'");
            word += text.substr(i + 1, end - i - 1);
            i = end;
        } else if (c == '"') {
            for (++i; i < text.size() && text[i] != '"'; ++i) {
                if (text[i] == '\\' && i + 1 < text.size() && std::string("\"\\$`").find(text[i + 1]) != std::string::npos)
                    ++i;
                word += text[i];
            }
            if (i == text.size()) throw UsageError(option + ": a \" without its closing \" in '" + text + "'");
        } else if (c == '\\') {
            if (++i == text.size()) throw UsageError(option + ": a \\ with nothing after it in '" + text + "'");
            word += text[i];
        } else {
            word += c;
        }
    }
    if (in_word) words.push_back(word);
    return words;
}

// Whether `words` give the option `name` (as `name VALUE` or `name=VALUE`).
bool givesOption(const std::vector<std::string>& words, const std::string& name) {
    for (const std::string& w : words)
        if (w == name || w.rfind(name + "=", 0) == 0) return true;
    return false;
}

// The last line a child wrote to `path` (its error), without the progress lines before it.
std::string lastLine(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t end = text.find_last_not_of("\r\n");
    if (end == std::string::npos) return "";
    const size_t begin = text.find_last_of("\r\n", end) + 1;  // npos + 1: from the start
    return text.substr(begin, end + 1 - begin);
}

// One `bench video` of `executable`, its output to /dev/null and its messages to `messages`,
// its figures through a baseline file. `bench_args` add to or override the options compare
// gives (--independent-frames 0).
BenchBaseline benchOnce(const std::string& executable, const std::vector<std::string>& bench_args,
                        const std::string& figures, const std::string& messages) {
    std::vector<std::string> words = {executable, "bench", "video"};
    words.insert(words.end(), bench_args.begin(), bench_args.end());
    if (!givesOption(bench_args, "--independent-frames")) words.insert(words.end(), {"--independent-frames", "0"});
    words.insert(words.end(), {"--save-baseline", figures});
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, messages.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    std::error_code ec;
    fs::remove(figures, ec);  // a run that writes none must not read the last one's
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, executable.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) throw IoError(executable + ": cannot be run: " + std::strerror(spawned));
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFSIGNALED(status))
        throw IoError(executable + ": bench video was killed by signal " + std::to_string(WTERMSIG(status)));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        const std::string why = lastLine(messages);
        throw IoError(executable + ": bench video failed (exit " + std::to_string(WEXITSTATUS(status)) + ")" +
                      (why.empty() ? "" : ": " + why));
    }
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
        .option("--bench", "\"OPTIONS\"", "options for bench video, in one argument, split as a shell splits them "
                                       "(quotes and \\); they add to or override compare's --independent-frames 0 "
                                       "(default: bench video's defaults)");
    if (!parser.parse(args)) return 0;
    const std::string builds[2] = {parser.required("--old"), parser.required("--new")};
    for (const std::string& build : builds)
        if (access(build.c_str(), X_OK) != 0) throw UsageError(build + ": not an executable");
    const int rounds = parser.integer("--rounds", 5, 1, 100);
    const std::vector<std::string> bench_args = shellWords("--bench", parser.text("--bench"));
    if (givesOption(bench_args, "--save-baseline"))
        throw UsageError("--bench: --save-baseline is bench compare's own (it reads each run's figures through it)");
    const std::string stem = (fs::temp_directory_path() / ("analogies-compare-" + std::to_string(getpid()))).string();
    const std::string figures = stem + ".txt", messages = stem + ".log";

    struct RemoveFiles {
        std::vector<std::string> paths;
        ~RemoveFiles() {
            std::error_code ec;
            for (const std::string& path : paths) fs::remove(path, ec);
        }
    } remove_files{{figures, messages}};
    std::vector<double> medians[2], firsts[2], ratios;
    for (int r = 0; r < rounds; ++r) {
        double round_median[2] = {0.0, 0.0};
        for (int i = 0; i < 2; ++i) {
            const int b = r % 2 == 0 ? i : 1 - i;
            std::fprintf(stderr, "\rround %d/%d: %s   ", r + 1, rounds, b == 0 ? "old" : "new");
            BenchBaseline run;
            try {
                run = benchOnce(builds[b], bench_args, figures, messages);
            } catch (const std::exception&) {
                std::fprintf(stderr, "\n");  // the error on a line of its own, after the round's
                throw;
            }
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

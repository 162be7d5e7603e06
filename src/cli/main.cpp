// analogies: learn a style from an example pair A : A' and apply it to images and videos.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <malloc.h>
#include <map>
#include <new>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <poll.h>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/hand_off.hpp"
#include "cli/interrupt.hpp"
#include "cli/printable.hpp"
#include "io/image_formats.hpp"

namespace {

using analogies::cli::printable;
using Command = int (*)(const std::vector<std::string>&);

// Built twice (src/cli/CMakeLists.txt): as analogies-full, which runs every command, and with
// ANALOGIES_HANDS_OFF as `analogies`, which runs the commands that need no video library and
// hands the others to analogies-full (hand_off.hpp). Their table is one.
#ifdef ANALOGIES_HANDS_OFF
constexpr bool kHandsOff = true;
#define IN_FULL(run) nullptr
#else
constexpr bool kHandsOff = false;
#define IN_FULL(run) run
#endif

// Each command, and what it does; a null command is analogies-full's.
const std::map<std::string, std::pair<Command, const char*>>& commands() {
    static const std::map<std::string, std::pair<Command, const char*>> table = {
        {"image", {analogies::cli::runImage, "stylize one image: A : A' :: B : B'"}},
        {"video", {IN_FULL(analogies::cli::runVideo), "stylize a video with temporal coherence"}},
        {"live",
         {IN_FULL(analogies::cli::runLive), "stylize a camera or a file live (window or --headless), and record"}},
        {"eval", {IN_FULL(analogies::cli::runEval), "measure quality: flicker, warp, psnr, epe"}},
        {"bench", {IN_FULL(analogies::cli::runBench), "measure speed and quality (bench image|video|quality)"}},
        {"styles", {analogies::cli::runStyles, "list the bundled styles"}},
        {"style", {analogies::cli::runStyle, "make a style folder from a painting or a pair (style make)"}},
        {"labels", {IN_FULL(analogies::cli::runLabels), "turn a video into a label video for texture by numbers"}},
        {"keyframes",
         {IN_FULL(analogies::cli::runKeyframes), "write frames of a clip to paint on (then video --keyframes)"}},
    };
    return table;
}

// A run opens its inputs, outputs, partial files and FFmpeg's own handles: fewer than this and
// one of them fails part-way with EMFILE (ulimit -n 6 failed a video with audio at its end).
constexpr rlim_t kMinOpenFiles = 32;

// The open-file limit raised to its hard limit; false where even that is below kMinOpenFiles.
bool enoughOpenFiles(rlim_t& limit) {
    rlimit files{};
    if (getrlimit(RLIMIT_NOFILE, &files) != 0) return true;
    if (files.rlim_cur < kMinOpenFiles && files.rlim_cur < files.rlim_max) {
        files.rlim_cur = files.rlim_max;
        setrlimit(RLIMIT_NOFILE, &files);
    }
    limit = files.rlim_cur;
    return files.rlim_cur >= kMinOpenFiles;
}

void printUsage(std::FILE* to) {
    std::fprintf(to,
                 "usage: analogies COMMAND [options]   (analogies help COMMAND, or COMMAND --help, for its "
                 "options)\n\ncommands:\n");
    for (const auto& [name, entry] : commands()) std::fprintf(to, "  %-10s %s\n", name.c_str(), entry.second);
    std::fprintf(to, "\n  --version   print the version\n");
}

struct FileId {
    bool open;
    dev_t dev;
    ino_t ino;
};

FileId stdoutId() {
    struct stat st {};
    const bool open = fstat(STDOUT_FILENO, &st) == 0;
    return {open, st.st_dev, st.st_ino};
}

// Whether stdout is a pipe that nobody reads any more.
bool readerGone() {
    pollfd p{STDOUT_FILENO, POLLOUT, 0};
    return poll(&p, 1, 0) == 1 && (p.revents & POLLERR);
}

// What a command printed must have reached stdout: a full disk or a reader that went away is an
// error in one line (exit 1, or 141 for the reader, as a shell reports a broken pipe), whatever
// the command. Frames on stdout (-o -) moved it (stdoutForFrames): their writer reports its own.
int finishStdout(const std::string& who, const FileId& at_start, int code) {
    const FileId now = stdoutId();
    if (at_start.open && (now.dev != at_start.dev || now.ino != at_start.ino)) return code;
    errno = 0;
    const bool flush_failed = std::fflush(stdout) != 0;  // first: std::cout's flush flushes stdout too
    const int reason = flush_failed ? errno : 0;
    std::cout.flush();
    if (!flush_failed && !std::ferror(stdout) && !std::cout.bad()) return code;
    if (reason == EPIPE || readerGone()) {
        std::fprintf(stderr, "%s: stdout: the reader closed the pipe\n", who.c_str());
        return analogies::cli::kBrokenPipeExitCode;
    }
    std::fprintf(stderr, "%s: stdout: could not be written: %s\n", who.c_str(),
                 reason ? std::strerror(reason) : "a write failed");
    return code != 0 ? code : 1;
}

int run(const std::string& name, const std::vector<std::string>& args, char** argv) {
    if (name == "--help" || name == "-h" || name == "help") {
        if (args.empty()) {
            printUsage(stdout);
            return 0;
        }
        // analogies help video: the command's own help.
        if (args.size() == 1 && commands().count(args[0])) return run(args[0], {"--help"}, argv);
        std::fprintf(stderr, "analogies %s: give one command to show the help of (see analogies --help), got '%s'\n",
                     name.c_str(), printable(args[0]).c_str());
        return 2;
    }
    if (name == "--version") {
        if (!args.empty()) {
            std::fprintf(stderr, "analogies --version: takes nothing after it, got '%s'\n", printable(args[0]).c_str());
            return 2;
        }
        std::printf("analogies %s\n", ANALOGIES_VERSION);
        return 0;
    }
    const auto command = commands().find(name);
    if (command == commands().end()) {
        std::fprintf(stderr, "analogies: unknown command '%s' (see analogies --help)\n", printable(name).c_str());
        return 2;
    }
    if constexpr (kHandsOff)
        if (!command->second.first) analogies::cli::handOff(argv);
    // Our messages say what went wrong; OpenCV's own log lines ("[ WARN:0@0.1] global ...") would
    // follow them with its view of the same thing.
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    rlim_t open_files = 0;
    if (!enoughOpenFiles(open_files)) {
        std::fprintf(stderr,
                     "analogies %s: too many open files (EMFILE) ahead: ulimit -n allows %llu, and a run may "
                     "need %llu (its inputs, outputs, partial files and FFmpeg's own); raise it with ulimit -n\n",
                     name.c_str(), static_cast<unsigned long long>(open_files),
                     static_cast<unsigned long long>(kMinOpenFiles));
        return 1;
    }
    const char* doing = command->second.second;
    const auto outOfMemory = [&](const std::string& detail) {
        std::fprintf(stderr,
                     "analogies %s: out of memory (%s): %s; give it more memory (ulimit -v, or free the "
                     "machine's)\n",
                     name.c_str(), doing, detail.c_str());
        return 1;
    };
    try {
        return command->second.first(args);
    } catch (const analogies::NotInThisExecutable&) {
        // Thrown in `analogies` only (not_in_this_executable.cpp), before the command's outputs and
        // its notes: it starts again in analogies-full.
        if constexpr (kHandsOff) analogies::cli::handOff(argv);
        return 1;
    } catch (const analogies::UsageError& e) {
        std::fprintf(stderr, "analogies %s: %s\n", name.c_str(), printable(e.what()).c_str());
        return 2;
    } catch (const std::bad_alloc&) {
        return outOfMemory("an allocation failed");
    } catch (const cv::Exception& e) {
        if (e.code == cv::Error::StsNoMem) return outOfMemory(e.err);
        // An OpenCV check that failed: its own words, on one line.
        std::fprintf(stderr, "analogies %s: error: OpenCV: %s (in %s)\n", name.c_str(), printable(e.err).c_str(),
                     e.func.c_str());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "analogies %s: error: %s\n", name.c_str(), printable(e.what()).c_str());
        return 1;
    }
}

}  // namespace

int main(int argc, char** argv) {
    // Two malloc arenas instead of glibc's one per thread: frames pass between the capture,
    // synthesis, recorder and OpenCV worker threads, and per-thread arenas left the resident
    // memory creeping (live, 320x240, 5,000 frames: +1 MiB over the last 3,000; flat with two).
    mallopt(M_ARENA_MAX, 2);
    // Freed blocks stay in the heap, not handed back to the kernel: a frame's planes (1.2 MB each
    // at 640x480) were mapped and unmapped every frame, a page fault each time a 4 kB page was
    // touched again (bench video, vtest at 640x480: 35 -> 31 ms a frame). The price: up to
    // 256 MB freed at the heap's top may stay resident (live, 320x240: peak RSS 139 MiB).
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    // At ulimit -f a write fails with EFBIG instead of killing the process, so that an output
    // is finished with the frames it holds, as on a full disk.
    signal(SIGXFSZ, SIG_IGN);
    if (argc < 2) {
        printUsage(stderr);
        return 2;
    }
    // A closed pipe is an error that the writer reports (exit 141), not a kill.
    signal(SIGPIPE, SIG_IGN);
    // A write error on stdout (a full disk behind >) then shows at the final flush, with its
    // reason: one in the middle of a text longer than stdio's own 4 KiB (a --help) leaves no errno.
    static char stdout_buffer[1 << 16];
    if (!isatty(STDOUT_FILENO)) std::setvbuf(stdout, stdout_buffer, _IOFBF, sizeof stdout_buffer);
    const FileId stdout_at_start = stdoutId();
    const std::string name = argv[1];
    const int code = run(name, std::vector<std::string>(argv + 2, argv + argc), argv);
    return finishStdout(commands().count(name) ? "analogies " + name : "analogies", stdout_at_start, code);
}

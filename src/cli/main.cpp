// analogies: learn a style from an example pair A : A' and apply it to images and videos.
#include <csignal>
#include <cstdio>
#include <malloc.h>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/commands.hpp"

namespace {

using Command = int (*)(const std::vector<std::string>&);

const std::map<std::string, std::pair<Command, const char*>>& commands() {
    static const std::map<std::string, std::pair<Command, const char*>> table = {
        {"image", {analogies::cli::runImage, "stylize one image: A : A' :: B : B'"}},
        {"video", {analogies::cli::runVideo, "stylize a video with temporal coherence"}},
        {"live", {analogies::cli::runLive, "stylize a camera or a file live (window or --headless), and record"}},
        {"eval", {analogies::cli::runEval, "measure quality: flicker, warp, psnr, epe"}},
        {"bench", {analogies::cli::runBench, "measure speed and quality (bench image|video|quality)"}},
        {"styles", {analogies::cli::runStyles, "list the bundled styles"}},
        {"style", {analogies::cli::runStyle, "make a style folder from a painting or a pair (style make)"}},
        {"labels", {analogies::cli::runLabels, "turn a video into a label video for texture by numbers"}},
    };
    return table;
}

void printUsage(std::FILE* to) {
    std::fprintf(to, "usage: analogies COMMAND [options]   (analogies COMMAND --help for its options)\n\ncommands:\n");
    for (const auto& [name, entry] : commands()) std::fprintf(to, "  %-8s %s\n", name.c_str(), entry.second);
}

}  // namespace

int main(int argc, char** argv) {
    // Two malloc arenas instead of glibc's one per thread: frames pass between the capture,
    // synthesis, recorder and OpenCV worker threads, and per-thread arenas left the resident
    // memory creeping (live, 320x240, 5,000 frames: +1 MiB over the last 3,000; flat with two).
    mallopt(M_ARENA_MAX, 2);
    // At ulimit -f a write fails with EFBIG instead of killing the process, so that an output
    // is finished with the frames it holds, as on a full disk.
    signal(SIGXFSZ, SIG_IGN);
    if (argc < 2) {
        printUsage(stderr);
        return 2;
    }
    const std::string name = argv[1];
    if (name == "--help" || name == "-h" || name == "help") {
        printUsage(stdout);
        return 0;
    }
    const auto command = commands().find(name);
    if (command == commands().end()) {
        std::fprintf(stderr, "analogies: unknown command '%s' (see analogies --help)\n", name.c_str());
        return 2;
    }
    try {
        return command->second.first(std::vector<std::string>(argv + 2, argv + argc));
    } catch (const analogies::cli::UsageError& e) {
        std::fprintf(stderr, "analogies %s: %s\n", name.c_str(), e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "analogies %s: error: %s\n", name.c_str(), e.what());
        return 1;
    }
}

// analogies keyframes: frames of a clip to paint on, exactly as `video` sees them.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/keyframe_files.hpp"
#include "cli/options.hpp"
#include "cli/printable.hpp"
#include "cli/progress.hpp"
#include "io/file_roles.hpp"
#include "io/image_io.hpp"
#include "io/video_io.hpp"

namespace analogies::cli {
namespace fs = std::filesystem;
namespace {

std::vector<int> framesAt(const std::string& list) {
    std::vector<int> frames;
    size_t at = 0;
    while (at <= list.size()) {
        const size_t comma = std::min(list.find(',', at), list.size());
        long frame = -1;
        if (!parseWhole(list.substr(at, comma - at), frame) || frame < 0 || frame > 999999999)
            throw UsageError("--at " + list + ": give frame numbers from 0, separated by commas (0,120,240)");
        if (std::find(frames.begin(), frames.end(), frame) != frames.end())
            throw UsageError("--at " + list + ": frame " + std::to_string(frame) + " is given twice");
        frames.push_back(static_cast<int>(frame));
        at = comma + 1;
    }
    std::sort(frames.begin(), frames.end());
    return frames;
}

void writeKeyframe(const std::string& folder, int frame, const cv::Mat& image) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw fileError(folder, "cannot be made: " + ec.message());
    // The copy to paint first, never over another run's: the frame beside it is then its own.
    writeImage(keyframePaintingPath(folder, frame), image, Existing::Keep);
    writeImage(keyframeFramePath(folder, frame), image);
}

}  // namespace

int runKeyframes(const std::vector<std::string>& args) {
    ArgParser parser("analogies keyframes -i INPUT (--at N,N,... | --every N) -o FOLDER [--size WxH]",
                     "Writes frames of a video to paint on, exactly as analogies video sees them (the same decoder,\n"
                     "the same working size): FOLDER/NNNNN.png, and FOLDER/NNNNN-paint.png, a copy to paint over\n"
                     "in any paint program. Then: analogies video -i INPUT --keyframes FOLDER -o OUTPUT, with the\n"
                     "same --size. Paintings already in FOLDER are never overwritten.");
    parser.file("-i", "INPUT", "the video (any file FFmpeg reads, an image sequence, or a .y4m file)", Dash::Refused)
        .file("-o", "FOLDER", "where the frames go (made where it is missing)", Dash::Refused)
        .option("--at", "N,N,...", "the frames to write, counted from 0")
        .option("--every", "N", "every Nth frame, from frame 0")
        .option("--size", "WxH", "the working size video will be given (default: the input's)");
    if (!parser.parse(args)) return 0;
    installInterruptHandler();
    const std::string input = parser.required("-i"), folder = parser.required("-o");
    if (parser.has("--at") == parser.has("--every")) throw UsageError("give --at N,N,... or --every N (one of them)");
    const std::vector<int> at = parser.has("--at") ? framesAt(parser.text("--at")) : std::vector<int>{};
    const int every = parser.integer("--every", 0, 1, 1000000);
    const auto wanted = [&](int frame) {
        return every > 0 ? frame % every == 0 : std::binary_search(at.begin(), at.end(), frame);
    };
    FileRoles().input("-i", input).output("-o", folder, OutputKind::Folder).check();
    std::error_code ec;
    if (fs::exists(folder, ec) && !fs::is_directory(folder, ec)) throw fileError(folder, "is a file, not a folder");
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
        const int frame = paintingFrame(entry.path().filename().string());
        if (frame >= 0 && wanted(frame))
            throw fileError(entry.path().string(),
                            "is there already (a painting?): it is kept; give another folder, "
                            "or remove it first");
    }

    VideoReader reader(input, interrupted);
    requireTargetSize(parser, input, readSize(parser, "--size", reader.frameSize()));
    const cv::Size size = readVideoSize(parser, "--size", reader.frameSize(), input);

    // --at's frames are written once every one is known to be there: a number past the end
    // leaves nothing behind.
    std::map<int, cv::Mat> held;
    std::vector<int> written;
    ProgressLine progress("keyframes", every > 0 ? reader.claimedFrames() : at.back() + 1);
    cv::Mat frame;
    while (!interrupted() && (every > 0 || reader.framesRead() <= at.back()) && reader.read(frame)) {
        for (const std::string& note : reader.takeNotes()) std::fprintf(stderr, "\n%s\n", printable(note).c_str());
        const int index = reader.framesRead() - 1;
        if (wanted(index)) {
            if (every > 0)
                writeKeyframe(folder, index, fitFrame(frame, size));
            else
                held[index] = fitFrame(frame, size);
            written.push_back(index);
        }
        progress.update(reader.framesRead(), std::to_string(written.size()) + " keyframes");
    }
    progress.finish(reader.framesRead(), std::to_string(written.size()) + " keyframes");
    if (interrupted() && every == 0) throw IoError(input + ": interrupted before the last keyframe: nothing written");
    if (every == 0 && held.size() < at.size())
        throw UsageError("--at: frame " + std::to_string(at[held.size()]) + " is past the " +
                         std::to_string(reader.framesRead()) + " frames of " + input + ": nothing written");
    for (const auto& [index, image] : held) writeKeyframe(folder, index, image);
    std::string list;
    for (size_t i = 0; i < written.size() && i < 8; ++i) list += (i ? ", " : "") + std::to_string(written[i]);
    if (written.size() > 8) list += ", ...";
    std::printf(
        "%s: %zu keyframes (frames %s) at %dx%d; paint over the NNNNN-paint.png copies, then: analogies video "
        "-i %s --keyframes %s%s -o OUTPUT\n",
        printable(folder).c_str(), written.size(), list.c_str(), size.width, size.height, printable(input).c_str(),
        printable(folder).c_str(), parser.has("--size") ? (" --size " + parser.text("--size")).c_str() : "");
    return interrupted() ? kInterruptedExitCode : 0;
}

}  // namespace analogies::cli

#include "cli/keyframe_files.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cli/printable.hpp"
#include "io/image_io.hpp"

namespace analogies::cli {
namespace fs = std::filesystem;
namespace {

std::string sizeText(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

std::vector<KeyframePainting> folderPaintings(const std::string& folder) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw fileError(folder, fs::exists(folder, ec) ? "is not a folder (--keyframes takes the folder of paintings)"
                                                       : "no such folder");
    std::vector<KeyframePainting> found;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
        const int frame = paintingFrame(entry.path().filename().string());
        if (frame >= 0) found.push_back({frame, entry.path().string(), true});
    }
    if (ec) throw fileError(folder, "cannot be listed: " + ec.message());
    if (found.empty())
        throw fileError(folder, "holds no painting (NNNNN-paint.png: analogies keyframes writes them, to paint over)");
    return found;
}

}  // namespace

void addKeyframeOptions(ArgParser& parser) {
    parser
        .file("--keyframes", "FOLDER",
              "painted keyframes: each NNNNN-paint.png there paints frame NNNNN of the "
              "input (analogies keyframes makes the folder); instead of a style",
              Dash::Refused)
        .repeatable("--keyframe", "N=PAINTING", "a painting of the input's frame N (from 0); repeatable");
}

bool hasKeyframes(const ArgParser& parser) { return parser.has("--keyframes") || parser.has("--keyframe"); }

std::vector<KeyframePainting> keyframePaintings(const ArgParser& parser) {
    std::vector<KeyframePainting> paintings;
    if (parser.has("--keyframes")) paintings = folderPaintings(parser.text("--keyframes"));
    for (const std::string& given : parser.texts("--keyframe")) {
        const size_t equals = given.find('=');
        long frame = -1;
        if (equals == std::string::npos || !parseWhole(given.substr(0, equals), frame) || frame < 0 ||
            frame > 999999999 || equals + 1 == given.size())
            throw UsageError("--keyframe " + given + ": give N=PAINTING, N the frame it paints (from 0)");
        paintings.push_back({static_cast<int>(frame), given.substr(equals + 1), false});
    }
    std::stable_sort(paintings.begin(), paintings.end(),
                     [](const KeyframePainting& x, const KeyframePainting& y) { return x.frame < y.frame; });
    for (size_t i = 1; i < paintings.size(); ++i)
        if (paintings[i].frame == paintings[i - 1].frame)
            throw UsageError("frame " + std::to_string(paintings[i].frame) + " has two paintings: " +
                             paintings[i - 1].path + " and " + paintings[i].path + " (keep one)");
    return paintings;
}

std::vector<Keyframe> readPaintings(const std::vector<KeyframePainting>& paintings, cv::Size size) {
    std::vector<Keyframe> keyframes;
    for (const KeyframePainting& p : paintings) {
        cv::Mat painting = readImage(p.path);
        if (painting.size() != size)
            throw fileError(p.path, sizeText(painting.size()) + ", not the frame's " + sizeText(size) +
                                        " (paint over the frame at its own size; video's --size must be the one the "
                                        "keyframes were made at)");
        keyframes.push_back({p.frame, std::move(painting)});
    }
    return keyframes;
}

void checkKeyframes(std::vector<Keyframe>& keyframes, const std::vector<KeyframePainting>& paintings,
                    FrameStore& frames, int frame_count, const std::string& clip) {
    std::vector<Keyframe> kept;
    for (size_t i = 0; i < keyframes.size(); ++i) {
        if (keyframes[i].frame >= frame_count)
            throw UsageError(paintings[i].path + ": paints frame " + std::to_string(keyframes[i].frame) +
                             ", past the " + std::to_string(frame_count) + " frames of " + clip);
        if (paintings[i].from_folder &&
            cv::norm(keyframes[i].painting, frames.get(keyframes[i].frame), cv::NORM_INF) == 0) {
            std::fprintf(stderr, "%s: not painted yet (still the frame itself): left out\n",
                         printable(paintings[i].path).c_str());
            continue;
        }
        kept.push_back(std::move(keyframes[i]));
    }
    if (kept.empty()) throw IoError(clip + ": no keyframe is painted yet: paint over the NNNNN-paint.png copies first");
    keyframes = std::move(kept);
}

}  // namespace analogies::cli

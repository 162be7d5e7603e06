// analogies bench quality: the temporal method against its frame-by-frame baseline on the
// tests' clips, every figure of issue 3 beside its bar, saying which hold.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "cli/commands.hpp"
#include "cli/install_paths.hpp"
#include "cli/options.hpp"
#include "cli/video_options.hpp"
#include "engine/temporal_synthesizer.hpp"
#include "eval/clip_quality.hpp"
#include "eval/known_filters.hpp"
#include "eval/structure_quality.hpp"
#include "eval/style_quality.hpp"
#include "io/image_io.hpp"

namespace analogies::cli {
namespace {

struct ClipSpec {
    const char* name;
    const char* path;  // under the data folder
    int frames;
};
const ClipSpec kClips[] = {{"vtest", "video/vtest.avi", 60}, {"realshort", "video/realshort.mp4", 36}};

// People, for the structure issue's face bar: a photo and a webcam clip of a talking head.
const ClipSpec kPeople[] = {{"astronaut", "stills/astronaut.png", 1}, {"webcam", "video/kphotoalbum_movie.avi", 30}};
// A of the learned blur.
const char* const kBlurExample = "stills/baboon.jpg";

// A person a few metres from a 640x480 camera, for the live working sizes: the photo's person
// (a face some 75 px tall) walking slowly across a room.
const char* const kRoom = "stills/home.jpg";
const cv::Size kCamera(640, 480);
constexpr int kPersonSide_px = 240, kPersonFrames = 12, kPersonStep_px = 3;
const cv::Size kLiveWorkingSizes[] = {{160, 120}, {240, 180}, {320, 240}};

// Every file it reads, under the data folder.
std::vector<std::string> dataFiles() {
    std::vector<std::string> files = {kBlurExample, kRoom};
    for (const ClipSpec& clip : kClips) files.push_back(clip.path);
    for (const ClipSpec& people : kPeople) files.push_back(people.path);
    return files;
}

int bars_missed = 0;

void bar(const char* what, double value, const char* relation, double limit, bool holds) {
    std::printf("    %-34s %8.3f  bar %s %-6.3g %s\n", what, value, relation, limit, holds ? "holds" : "MISSED");
    bars_missed += !holds;
}

std::vector<cv::Mat> personInRoom(const std::string& data) {
    const cv::Mat room = fitFrame(readImage(data + "/" + kRoom), kCamera);
    cv::Mat person;
    cv::resize(readImage(data + "/" + kPeople[0].path), person, {kPersonSide_px, kPersonSide_px}, 0, 0, cv::INTER_AREA);
    std::vector<cv::Mat> frames;
    for (int t = 0; t < kPersonFrames; ++t) {
        cv::Mat frame = room.clone();
        person.copyTo(frame(cv::Rect({200 + kPersonStep_px * t, kCamera.height - kPersonSide_px}, person.size())));
        frames.push_back(frame);
    }
    return frames;
}

// The faces of personInRoom kept at the camera's size, synthesised at each of the live
// preview's working sizes and drawn at 640x480 with the painting's detail, as the window does.
void benchFacesAtWorkingSizes(FaceDetector& detector, const std::string& data, const StylePair& style,
                              const TemporalParams& params) {
    const std::vector<cv::Mat> camera = personInRoom(data);
    for (const cv::Size working : kLiveWorkingSizes) {
        TemporalSynthesizer synthesizer(style.a, style.a_prime, params);
        FaceFigures faces;
        for (const cv::Mat& frame : camera) {
            cv::Mat b;
            cv::resize(frame, b, working, 0, 0, cv::INTER_AREA);
            faces += measureFaces(detector, frame, outputAt(synthesizer.process(b), kCamera));
        }
        std::printf("person in a room, 640x480, face about 75 px: synthesised at %dx%d, faces kept %d of %d\n",
                    working.width, working.height, faces.kept, faces.found);
    }
}

// The style over the photos and clips of people: faces kept (the bar) and the fine structure.
void benchFaces(const std::string& data, const StylePair& style, const TemporalParams& params, cv::Size size) {
    if (!std::filesystem::exists(kDefaultFaceCascade)) {
        std::printf("people: not measured: no face cascade at %s (Debian: apt-get install opencv-data)\n",
                    kDefaultFaceCascade);
        return;
    }
    FaceDetector detector(kDefaultFaceCascade);
    for (const ClipSpec& people : kPeople) {
        const std::string path = data + "/" + people.path;
        const std::vector<cv::Mat> frames =
            people.frames == 1 ? std::vector<cv::Mat>{fitInside(readImage(path), {std::max(size.width, size.height),
                                                                                  std::max(size.width, size.height)})}
                               : readClip(path, people.frames, size);
        std::fprintf(stderr, "%s / style: %zu frame(s), faces...\n", people.name, frames.size());
        const StyleQuality q = evaluateStyle(frames, style.a, style.a_prime, params, {}, false, &detector);
        std::printf("%s, style, %zu frame(s) at %dx%d (temporal)\n", people.name, frames.size(), frames.front().cols,
                    frames.front().rows);
        std::printf("    fine structure kept                %.3f\n", q.structure);
        if (!q.faces.keptShare()) {
            std::printf("    faces                              no faces found\n");
            continue;
        }
        std::printf("    faces kept                         %d of %d; detail inside them %.3f\n", q.faces.kept,
                    q.faces.found, *q.faces.fineZncc());
        bar("faces kept", *q.faces.keptShare(), ">=", StructureBars::kFacesKeptMin,
            *q.faces.keptShare() >= StructureBars::kFacesKeptMin);
    }
    benchFacesAtWorkingSizes(detector, data, style, params);
}

}  // namespace

int benchQuality(const std::vector<std::string>& args) {
    ArgParser parser(
        "analogies bench quality [options]",
        "Runs the temporal method and the --independent baseline on vtest.avi (static camera, 60\n"
        "frames) and realshort.mp4 (handheld, 36 frames) at 320x240, with a style (--style, default\n"
        "the default style) and a learned Gaussian blur (A = stills/baboon.jpg), and prints every figure beside its "
        "bar;\n"
        "then the style on people (stills/astronaut.png and 30 frames of video/kphotoalbum_movie.avi): the\n"
        "faces OpenCV's frontal-face cascade finds in B that it still finds in B', and the fine structure kept;\n"
        "and the faces kept of the photo's person walking across a 640x480 room (stills/home.jpg), synthesised\n"
        "at the live preview's working sizes 160x120, 240x180 and 320x240 and drawn at 640x480.");
    parser
        .file("--data", "DIR",
              "the folder of those files (default: the checkout's tests/data/debian, which "
              "scripts/setup.sh fetches)",
              Dash::Refused)
        .option("--clip", "NAME", "vtest, realshort, people or all (default all)")
        .option("--pair", "NAME", "style, blur or all (default all)")
        .option("--frames", "N", "frames per clip instead of 60 / 36")
        .option("--temporal-candidate", "on|off", "offer s_t-1(prev(p)) to searched pixels (default on)");
    addStyleOptions(parser);
    addTemporalOptions(parser);
    if (!parser.parse(args)) return 0;
    const std::string data = parser.has("--data") ? parser.text("--data") : testDataDir(dataFiles(), "--data DIR");
    for (const std::string& file : dataFiles()) requireRegularFile(data + "/" + file, "a file of the tests' data");
    const std::string clip_choice = parser.choice("--clip", {"all", "vtest", "realshort", "people"});
    const std::string pair_choice = parser.choice("--pair", {"all", "style", "blur"});
    const StylePair style = loadStyle(parser);
    TemporalParams base = readTemporalParams(parser, style.settings);
    TemporalParams blur_base = readTemporalParams(parser);  // the learned filter takes no style's settings
    base.coherence.temporal_candidate = blur_base.coherence.temporal_candidate =
        parser.choice("--temporal-candidate", {"on", "off"}) == "on";
    const cv::Size size(320, 240);
    const cv::Mat photo = fitFrame(readImage(data + "/" + kBlurExample), size);

    for (const ClipSpec& clip : kClips) {
        if (clip_choice != "all" && clip_choice != clip.name) continue;
        const int count = parser.integer("--frames", clip.frames, 2, 10000);
        const std::vector<cv::Mat> frames = readClip(data + "/" + clip.path, count, size);
        for (const char* pair : {"style", "blur"}) {
            if (pair_choice != "all" && pair_choice != pair) continue;
            const bool blur = std::string(pair) == "blur";
            TemporalParams params = blur ? blur_base : base;
            if (blur) {
                params.analogy.kappa = 0.0f;
                params.analogy.color = ColorMode::Luminance;
            }
            std::fprintf(stderr, "%s / %s: %zu frames, temporal and independent...\n", clip.name, pair, frames.size());
            const ClipQuality q = blur ? evaluateClip(frames, photo, gaussianBlur(photo), params, gaussianBlur)
                                       : evaluateClip(frames, style.a, style.a_prime, params);
            std::printf("%s, %s, %zu frames at 320x240 (temporal vs independent)\n", clip.name, pair, frames.size());
            std::printf("    flicker on static pixels           %.3f vs %.3f\n", q.temporal.flicker.mean_change,
                        q.independent.flicker.mean_change);
            std::printf("    warping error                      %.3f vs %.3f (input %.3f, %.0f%% of pixels valid)\n",
                        q.temporal.warping_error, q.independent.warping_error, q.input_warping_error,
                        100 * q.valid_flow_share);
            if (blur)
                std::printf("    fidelity to f(B), PSNR             %.2f vs %.2f dB\n", q.temporal.fidelity_db,
                            q.independent.fidelity_db);
            std::printf("    modes (frames 2.., all levels)     copy %.1f%%  shortcut %.1f%%  full %.1f%%\n",
                        100 * q.temporal.copy_share, 100 * q.temporal.shortcut_share, 100 * q.temporal.full_share);
            std::printf("    median ms per frame                %.1f vs %.1f (%.1f vs %.1f fps)\n",
                        q.temporal.median_frame_ms, q.independent.median_frame_ms, 1000 / q.temporal.median_frame_ms,
                        1000 / q.independent.median_frame_ms);
            bar("flicker ratio", q.flickerRatio(), "<=", TemporalBars::kFlickerMax,
                q.flickerRatio() <= TemporalBars::kFlickerMax);
            bar("warping error ratio", q.warpRatio(), "<=", TemporalBars::kWarpMax,
                q.warpRatio() <= TemporalBars::kWarpMax);
            if (blur) {
                const double loss = q.independent.fidelity_db - q.temporal.fidelity_db;
                bar("fidelity loss, dB", loss, "<=", TemporalBars::kFidelityLossMax_db,
                    loss <= TemporalBars::kFidelityLossMax_db);
            }
            if (std::string(clip.name) == "vtest")
                bar("copy share", q.temporal.copy_share, ">=", TemporalBars::kStaticCopyMin,
                    q.temporal.copy_share >= TemporalBars::kStaticCopyMin);
            std::fflush(stdout);
        }
    }
    if ((clip_choice == "all" || clip_choice == "people") && pair_choice != "blur") benchFaces(data, style, base, size);
    std::printf("%d bar(s) missed\n", bars_missed);
    return bars_missed ? 3 : 0;
}

}  // namespace analogies::cli

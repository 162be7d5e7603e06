// analogies eval: the quality measures of docs/QUALITY.md on files, as a table or JSON.
#include <cmath>
#include <filesystem>
#include <limits>
#include <cstdio>
#include <map>
#include <optional>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/printable.hpp"
#include "cli/video_options.hpp"
#include "engine/label_map.hpp"
#include "engine/motion.hpp"
#include "engine/pyramid.hpp"
#include "engine/style_model.hpp"
#include "eval/metrics.hpp"
#include "eval/structure_quality.hpp"
#include "eval/style_quality.hpp"
#include "eval/video_metrics.hpp"
#include "io/flow_io.hpp"
#include "io/image_io.hpp"
#include "io/image_sequence.hpp"
#include "io/video_io.hpp"

namespace analogies::cli {
namespace {

struct Figure {
    std::string name;
    double value;
    std::string why_undefined = "nothing to measure (0 / 0)";  // said where the value is NaN
};
using Figures = std::vector<Figure>;

// What a figure that is no number says instead: "undefined: why" or "infinite: why".
std::string notANumber(const Figure& figure) {
    return std::isnan(figure.value) ? "undefined: " + figure.why_undefined
                                    : "infinite: a division by zero (for PSNR: the two are identical)";
}

// JSON has no inf or nan: such a figure is null, with a "<name>_note" that says why; the table
// says it in words.
void report(const std::string& title, const Figures& figures, bool json) {
    if (json) {
        std::printf("{\"measure\": \"%s\"", title.c_str());
        for (const Figure& f : figures) {
            if (std::isfinite(f.value)) {
                std::printf(", \"%s\": %.6g", f.name.c_str(), std::abs(f.value) < 1e-12 ? 0.0 : f.value);
                continue;
            }
            std::printf(", \"%s\": null, \"%s_note\": \"%s\"", f.name.c_str(), f.name.c_str(), notANumber(f).c_str());
        }
        std::printf("}\n");
        return;
    }
    std::printf("%s\n", title.c_str());
    for (const Figure& f : figures)
        if (std::isfinite(f.value))
            std::printf("  %-28s %12.4f\n", f.name.c_str(), f.value);
        else
            std::printf("  %-28s %s\n", f.name.c_str(), notANumber(f).c_str());
}

// A still image (as one frame) or every frame of a video, scaled to `size` where it is given.
std::vector<cv::Mat> loadFrames(const std::string& path, cv::Size size, int max_frames) {
    if (!isSequencePattern(path)) requireRegularFile(path, "an image or a video");
    if (!isStillImage(path)) return readClip(path, max_frames, size);
    const cv::Mat image = readImage(path);
    return {size.area() > 0 ? fitFrame(image, size) : image};
}

struct Pair {
    std::vector<cv::Mat> input, result;
};

ArgParser pairParser(const std::string& name, const std::string& summary) {
    ArgParser parser("analogies eval " + name + " -i INPUT --result STYLIZED [--size WxH] [--frames N] [--json]",
                     summary);
    parser.file("-i", "INPUT", "the unfiltered video", Dash::Refused)
        .file("--result", "STYLIZED", "its stylization, frame for frame", Dash::Refused)
        .option("--size", "WxH", "compare at this size (default: the result's)")
        .option("--frames", "N", "only the first N frames")
        .flag("--json", "print one JSON object instead of a table");
    return parser;
}

Pair loadPair(const ArgParser& parser) {
    const int frames = parser.integer("--frames", 1 << 30, 2, 1 << 30);
    Pair pair;
    pair.result = loadFrames(parser.required("--result"), readSize(parser, "--size", {}), frames);
    pair.input = loadFrames(parser.required("-i"), pair.result.front().size(), frames);
    const size_t n = std::min(pair.input.size(), pair.result.size());
    if (n < 2)
        throw IoError(parser.text("-i") + " and " + parser.text("--result") + ": need at least two frames in both");
    if (pair.input.size() != pair.result.size())
        std::fprintf(stderr, "%s has %zu frames and %s %zu: compared over the first %zu\n", parser.text("-i").c_str(),
                     pair.input.size(), parser.text("--result").c_str(), pair.result.size(), n);
    pair.input.resize(n);
    pair.result.resize(n);
    return pair;
}

int flicker(const std::vector<std::string>& args) {
    ArgParser parser =
        pairParser("flicker", "Mean change of the result's luminance on pixels where the input is still.");
    if (!parser.parse(args)) return 0;
    const Pair p = loadPair(parser);
    const Flicker f = staticFlicker(p.input, p.result);
    report("flicker",
           {{"frames", static_cast<double>(p.input.size())},
            {"static_pixel_change", f.mean_change, "no pixel of the input is static"},
            {"static_pixels", static_cast<double>(f.static_pixels)}},
           parser.has("--json"));
    return 0;
}

constexpr const char* kFlowNeeds = "the reference flow (OpenCV's DIS)";
constexpr const char* kNoValidFlow = "the input's flow passes its forward-backward check nowhere";

int warp(const std::vector<std::string>& args) {
    ArgParser parser =
        pairParser("warp", "Warping error of the result along DIS flow of the input (forward-backward checked).");
    if (!parser.parse(args)) return 0;
    const Pair p = loadPair(parser);
    requireTargetSize(parser, parser.text("--result"), p.result.front().size(), kMinFlowSide_px, kFlowNeeds);
    const ReferenceFlow flow(p.input);
    report("warp",
           {{"frames", static_cast<double>(p.input.size())},
            {"warping_error", flow.warpingError(p.result), kNoValidFlow},
            {"input_warping_error", flow.warpingError(p.input), kNoValidFlow},
            {"valid_share", flow.validShare()}},
           parser.has("--json"));
    return 0;
}

// A still (one frame) or a video, a frame at a time: two long clips are compared without holding
// either.
class FrameStream {
public:
    explicit FrameStream(const std::string& path) {
        if (!isSequencePattern(path)) requireRegularFile(path, "an image or a video");
        if (!isStillImage(path))
            reader_.emplace(path);
        else
            still_ = readImage(path);
    }
    bool next(cv::Mat& frame) {
        if (reader_) return reader_->read(frame);
        if (still_.empty()) return false;
        frame = still_;
        still_.release();
        return true;
    }

private:
    std::optional<VideoReader> reader_;
    cv::Mat still_;
};

int psnr(const std::vector<std::string>& args) {
    ArgParser parser("analogies eval psnr --a X --b Y [--json]",
                     "Luminance PSNR and SSIM of two images or two videos.");
    parser.file("--a", "X", "image or video", Dash::Refused)
        .file("--b", "Y", "image or video of the same size and length", Dash::Refused)
        .flag("--json", "print one JSON object instead of a table");
    if (!parser.parse(args)) return 0;
    const std::string a_path = parser.required("--a"), b_path = parser.required("--b");
    FrameStream a(a_path), b(b_path);
    double psnr_sum = 0.0, ssim_sum = 0.0;
    long n = 0;
    cv::Mat fa, fb;
    bool more_a = a.next(fa), more_b = b.next(fb);
    for (; more_a && more_b; more_a = a.next(fa), more_b = b.next(fb), ++n) {
        if (fa.size() != fb.size())
            throw IoError(a_path + " and " + b_path + " differ in size at frame " + std::to_string(n));
        psnr_sum += psnrLuma(fa, fb);
        ssim_sum += ssimLuma(fa, fb);
    }
    if (more_a || more_b)
        std::fprintf(stderr, "%s is longer than %s: compared over the first %ld frames\n",
                     (more_a ? a_path : b_path).c_str(), (more_a ? b_path : a_path).c_str(), n);
    report("psnr",
           {{"frames", static_cast<double>(n)},
            {"psnr_db", psnr_sum / n, "no frame to compare"},
            {"ssim", ssim_sum / n, "no frame to compare"}},
           parser.has("--json"));
    return 0;
}

int epe(const std::vector<std::string>& args) {
    ArgParser parser("analogies eval epe --frame0 A.png --frame1 B.png --flow truth.flo [options]",
                     "Endpoint error of the motion estimator (frame0 -> frame1) against Middlebury ground truth: the\n"
                     "finest level's motion as the synthesizer finds it, over a pyramid of both frames.");
    parser.file("--frame0", "A.png", "first frame", Dash::Refused)
        .file("--frame1", "B.png", "second frame", Dash::Refused)
        .file("--flow", "truth.flo", "ground truth flow frame0 -> frame1", Dash::Refused)
        .flag("--mask-constant", "leave out pixels whose truth is exactly (1, 0) (Yosemite's sky)")
        .flag("--json", "print one JSON object instead of a table");
    const char* const motion_settings[] = {"motion_n", "levels", "motion"};
    for (const char* key : motion_settings) addSettingOption(parser, setting(key));
    if (!parser.parse(args)) return 0;
    TemporalParams params;
    for (const char* key : motion_settings) readSettingOption(parser, setting(key), params);
    cv::Mat f0, f1;
    cv::cvtColor(readImage(parser.required("--frame0")), f0, cv::COLOR_BGR2GRAY);
    cv::cvtColor(readImage(parser.required("--frame1")), f1, cv::COLOR_BGR2GRAY);
    const cv::Mat truth = readFlo(parser.required("--flow"));
    if (f0.size() != f1.size() || f0.size() != truth.size())
        throw IoError(parser.text("--flow") + ": the frames and the flow differ in size");
    // The levels and the search that the synthesizer's motion of frames this size goes through.
    cv::Mat estimate;
    MotionEstimator(params.coherence.n, params.motion_smoothness, params.motion_search)
        .estimatePyramid(f0, f1, levelsFor(f0.size(), params.analogy))
        .displacement.convertTo(estimate, CV_32FC2);
    cv::Mat mask(truth.size(), CV_8U, cv::Scalar(255));
    if (parser.has("--mask-constant"))
        for (int y = 0; y < truth.rows; ++y)
            for (int x = 0; x < truth.cols; ++x)
                if (truth.at<cv::Vec2f>(y, x) == cv::Vec2f(1.0f, 0.0f)) mask.at<uchar>(y, x) = 0;
    const EndpointError ours = endpointError(estimate, truth, mask);
    const EndpointError zero = endpointError(cv::Mat::zeros(truth.size(), CV_32FC2), truth, mask);
    const double nothing = std::numeric_limits<double>::quiet_NaN();  // no pixel has a known truth
    const double ours_px = ours.pixels ? ours.mean : nothing, zero_px = zero.pixels ? zero.mean : nothing;
    const std::string no_truth = "no pixel has a known (and unmasked) truth";
    report("epe",
           {{"endpoint_error_px", ours_px, no_truth},
            {"zero_flow_error_px", zero_px, no_truth},
            {"ratio", zero_px > 0 ? ours_px / zero_px : (ours_px == 0 ? nothing : ours_px / 0.0),
             ours.pixels ? "the truth is zero motion and so is the estimate" : no_truth},
            {"pixels", static_cast<double>(ours.pixels)}},
           parser.has("--json"));
    return 0;
}

int style(const std::vector<std::string>& args) {
    ArgParser parser(
        "analogies eval style [--style NAME|DIR | --a A --ap Ap] -i CLIP|PHOTO [--size WxH] [--frames N] [options]",
        "Runs a style over a clip (temporal and --independent) and prints the style bars: content and\n"
        "contrast kept (blurred luminance of B' against B), texture taken (residual histogram of B'\n"
        "against A', over that of B), flicker and warping error against --independent (bars meant\n"
        "for a static camera) and speed; then the fine structure kept (the agreement 2 cov / (var +\n"
        "var') of B's and B''s detail between 1 and 3 px) and the faces kept: the share of the faces OpenCV's "
        "frontal-face cascade\n"
        "finds in B that it still finds in B' at the same place (\"no faces found\" where B has none).\n"
        "A photo is a one-frame clip, without the temporal figures. A texture-by-numbers style\n"
        "(style.ini: labels = K) turns the clip into label maps first and measures the share of\n"
        "pixels that keep their label. A figure this input cannot give (a flat clip has no content to\n"
        "keep) is undefined: null in --json. Exit code 0 with every bar held, 3 with any missed or\n"
        "not measured.");
    addStyleOptions(parser);
    parser.file("-i", "CLIP|PHOTO", "real footage or a photo the style was not tuned on", Dash::Refused)
        .option("--size", "WxH",
                "working size (default 320x240; a photo is scaled down to fit inside it, keeping its aspect ratio)")
        .option("--frames", "N", "frames, 2-10000 (default 30)")
        .file("--faces", "CASCADE",
              std::string("the face cascade, or off (default ") + kDefaultFaceCascade + ", Debian's opencv-data)",
              Dash::Refused)
        .flag("--json", "print one JSON object instead of a table");
    addTemporalOptions(parser);
    if (!parser.parse(args)) return 0;
    if (parser.has("--independent")) throw UsageError("--independent: eval style runs both methods itself");
    const StylePair pair = loadStyle(parser);
    const TemporalParams params = readTemporalParams(parser, pair.settings);
    const cv::Size size = readSize(parser, "--size", {320, 240});
    const std::string input = parser.required("-i");
    const bool photo = isStillImage(input);
    if (photo && parser.has("--frames")) throw UsageError("--frames: " + input + " is a photo, one frame");
    std::vector<cv::Mat> frames = photo ? std::vector<cv::Mat>{fitInside(readImage(input), size)}
                                        : readClip(input, parser.integer("--frames", 30, 2, 10000), size);
    if (!photo && frames.size() < 2) throw IoError(input + ": needs at least two frames");
    if (photo)
        requireTargetSize(parser, input, frames.front().size());
    else
        requireTargetSize(parser, input, frames.front().size(), kMinFlowSide_px,
                          std::string("the synthesis and ") + kFlowNeeds);
    const std::string cascade = parser.has("--faces") ? parser.text("--faces") : kDefaultFaceCascade;
    std::optional<FaceDetector> faces;
    if (cascade != "off") {
        if (parser.has("--faces")) requireRegularFile(cascade, "a face cascade");
        if (std::filesystem::exists(cascade)) {
            try {
                faces.emplace(cascade);
            } catch (const std::runtime_error& e) {
                throw IoError(e.what());
            }
        } else {
            std::fprintf(stderr, "faces: not measured: no cascade at %s (Debian: apt-get install opencv-data)\n",
                         cascade.c_str());
        }
    }
    std::optional<LabelClasses> classes;
    if (const auto labels = pair.settings.value("labels")) {
        classes = fitLabelClasses(frames.front(), static_cast<int>(*labels));
        for (cv::Mat& f : frames) f = labelMap(f, *classes);
    }
    const StyleQuality q =
        evaluateStyle(frames, pair.a, pair.a_prime, params, classes, !photo, faces ? &*faces : nullptr);
    const std::vector<StyleBar> bars = styleBars(q, !photo);
    const std::optional<double> kept = q.faces.keptShare();
    int missed = 0, unmeasured = 0;
    for (const StyleBar& bar : bars) {
        unmeasured += !bar.measured();
        missed += bar.measured() && !bar.holds();
    }
    const int exit_code = missed || unmeasured ? 3 : 0;
    Figures figures = {{"frames", static_cast<double>(q.frames)}};
    for (const StyleBar& bar : bars) figures.push_back({bar.what, bar.value, bar.why_undefined});
    const double undefined = std::numeric_limits<double>::quiet_NaN();
    if (faces) {
        if (!kept) figures.push_back({"faces_kept", undefined, "no faces found in B"});
        figures.push_back({"faces_found", static_cast<double>(q.faces.found)});
        figures.push_back({"face_zncc", q.faces.fineZncc().value_or(undefined), "no faces found in B"});
    }
    const std::string no_detail = "B has no detail between 1 and 3 px to keep";
    figures.push_back({"structure", q.structure, no_detail});
    if (!photo) figures.insert(figures.end(), {{"median_frame_ms", q.median_frame_ms}, {"copy_share", q.copy_share}});
    figures.push_back({"bars_missed", static_cast<double>(missed)});
    figures.push_back({"bars_unmeasured", static_cast<double>(unmeasured)});
    if (parser.has("--json")) {
        report("style", figures, true);
        return exit_code;
    }
    std::printf("style %s on %s, %d frame(s) at %dx%d\n",
                pair.dir.empty() ? printable(pair.a_prime_path).c_str() : printable(pair.dir).c_str(),
                printable(input).c_str(), q.frames, frames.front().cols, frames.front().rows);
    for (const StyleBar& bar : bars)
        if (bar.measured())
            std::printf("  %-16s %8.3f   bar %s %-5.3g %s\n", bar.what, bar.value,
                        bar.at_least ? ">=" : "<=", bar.limit, bar.holds() ? "holds" : "MISSED");
        else
            std::printf("  %-16s undefined (%s)   bar %s %-5.3g not measured\n", bar.what, bar.why_undefined.c_str(),
                        bar.at_least ? ">=" : "<=", bar.limit);
    if (std::isnan(q.structure))
        std::printf("  %-16s undefined (%s)\n", "structure", no_detail.c_str());
    else
        std::printf("  %-16s %8.3f   (agreement of the detail between 1 and 3 px, B against B')\n", "structure",
                    q.structure);
    if (faces && kept)
        std::printf("  faces: %d of %d kept; ZNCC of sigma-1 px luminance inside them %.3f\n", q.faces.kept,
                    q.faces.found, *q.faces.fineZncc());
    else if (faces)
        std::printf("  faces: no faces found in B (nothing to measure)\n");
    if (!photo)
        std::printf("  median %.1f ms a frame (%.1f fps), copy %.0f %%; ", q.median_frame_ms,
                    q.median_frame_ms > 0 ? 1000.0 / q.median_frame_ms : 0.0, 100 * q.copy_share);
    std::printf("%d bar(s) missed", missed);
    if (unmeasured)
        std::printf(
            ", %d not measured (undefined on this input: it says nothing of the style; use footage with "
            "texture and motion)",
            unmeasured);
    std::printf("\n");
    return exit_code;
}

}  // namespace

int runEval(const std::vector<std::string>& args) {
    static const std::map<std::string, int (*)(const std::vector<std::string>&)> measures = {
        {"flicker", flicker}, {"warp", warp}, {"psnr", psnr}, {"epe", epe}, {"style", style}};
    if (args.empty() || args[0] == "--help") {
        std::printf("usage: analogies eval flicker|warp|psnr|epe|style [options]   (analogies eval MEASURE --help)\n");
        return args.empty() ? 2 : 0;
    }
    const auto m = measures.find(args[0]);
    if (m == measures.end())
        throw UsageError("unknown measure '" + args[0] + "' (known: flicker, warp, psnr, epe, style)");
    return m->second({args.begin() + 1, args.end()});
}

}  // namespace analogies::cli

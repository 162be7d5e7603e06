#include "cli/options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <opencv2/imgproc.hpp>

#include "cli/install_paths.hpp"
#include "engine/label_map.hpp"
#include "engine/pyramid.hpp"
#include "io/image_io.hpp"
#include "io/style_folder.hpp"
#include "io/video_io.hpp"

namespace analogies::cli {
namespace fs = std::filesystem;

void addStyleOptions(ArgParser& parser) {
    parser.file("--a", "A.png", "the unfiltered example A", Dash::Refused)
        .file("--ap", "Ap.png", "the filtered example A' (same size as A)", Dash::Refused)
        .file("--style", "NAME|DIR", std::string("a bundled style (analogies styles lists them) or a style folder, "
                                                 "instead of --a/--ap (default: ") + kDefaultStyle + ")", Dash::Refused);
}

void addStyleCacheOption(ArgParser& parser) {
    parser.file("--style-cache", "DIR|off",
                "where prepared styles are kept, so that a style starts at once the next time, or off "
                "(default: $ANALOGIES_CACHE, else $XDG_CACHE_HOME/analogies where it is an absolute path, else "
                "~/.cache/analogies)", Dash::Refused);
}

std::string styleCacheFolder(const ArgParser& parser) {
    const std::string folder = parser.has("--style-cache") ? parser.text("--style-cache") : StyleCache::defaultFolder();
    return folder == "off" ? "" : folder;
}

std::unique_ptr<StyleCache> openStyleCache(const ArgParser& parser) {
    const std::string folder = styleCacheFolder(parser);
    if (folder.empty()) return nullptr;
    return std::make_unique<StyleCache>(folder, [](const std::string& note) { std::fprintf(stderr, "%s\n", note.c_str()); });
}

std::string styleDir(const std::string& name_or_path) {
    const bool path = name_or_path.find('/') != std::string::npos || name_or_path == "." || name_or_path == "..";
    if (path) return openStyleFolder(name_or_path).dir;
    const std::string bundled = stylesRoot() + "/" + name_or_path;
    if (!name_or_path.empty() && isStyleFolder(bundled)) return bundled;
    if (!name_or_path.empty() && isStyleFolder(name_or_path)) return name_or_path;
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(stylesRoot(), ec))
        if (isStyleFolder(entry.path().string())) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    std::string known;
    for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
    const char* source = std::getenv("ANALOGIES_STYLES") && *std::getenv("ANALOGIES_STYLES") ? ", from ANALOGIES_STYLES" : "";
    throw UsageError("unknown style '" + name_or_path + "' (bundled in " + stylesRoot() + source + ": " +
                     (known.empty() ? (ec ? "cannot be read: " + ec.message() : std::string("none")) : known) +
                     "; or give a style folder's path)");
}

StylePair loadStyle(const ArgParser& parser) {
    const bool a = parser.has("--a"), ap = parser.has("--ap");
    if (a != ap) throw UsageError("--a and --ap go together: give both, or --style NAME");
    if (a && parser.has("--style")) throw UsageError("give either --a/--ap or --style, not both");
    std::string a_path = parser.text("--a"), ap_path = parser.text("--ap"), dir;
    StyleSettings settings;
    if (!a) {
        const StyleFolder folder = openStyleFolder(styleDir(parser.text("--style", kDefaultStyle)));
        dir = folder.dir;
        settings = folder.settings;
        a_path = folder.aPath();
        ap_path = folder.aPrimePath();
    }
    StylePair pair{readImage(a_path), readImage(ap_path), a_path, ap_path, dir, settings};
    if (std::min(pair.a.cols, pair.a.rows) < kMinCoarsestSide_px)
        throw IoError(a_path + ": " + std::to_string(pair.a.cols) + "x" + std::to_string(pair.a.rows) +
                      " is smaller than the " + std::to_string(kMinCoarsestSide_px) + "x" +
                      std::to_string(kMinCoarsestSide_px) + " needed by an example pair");
    if (pair.a.size() != pair.a_prime.size())
        throw IoError(ap_path + ": A' is " + std::to_string(pair.a_prime.cols) + "x" +
                         std::to_string(pair.a_prime.rows) + " but A (" + a_path + ") is " +
                         std::to_string(pair.a.cols) + "x" + std::to_string(pair.a.rows) +
                         ": the example pair must have one size");
    return pair;
}

void stopOnFullOutput(VideoWriter& writer, const std::string& why, const std::string& left_out) {
    writer.close();
    const int kept = writer.framesWritten();
    throw IoError(why + (kept == 0 ? std::string("; nothing was written")
                                   : "; stopped after " + std::to_string(kept) + " frame" + (kept == 1 ? "" : "s") +
                                         ", which the output keeps" + (left_out.empty() ? "" : " (without " + left_out + ")")));
}

void noteOlderSequenceFrames(const std::string& output, int frames_written) {
    if (sinkKind(output) != SinkKind::ImageSequence) return;
    std::vector<SequenceFrame> older;
    for (const SequenceFrame& frame : sequenceFrames(output))
        if (frame.number < 1 || frame.number > frames_written) older.push_back(frame);
    if (older.empty()) return;
    std::fprintf(stderr, "%s: %zu older files match the pattern beside the %d frames written (%s%s): they are left as "
                         "they were; remove them before reading the sequence back\n",
                 output.c_str(), older.size(), frames_written, older.front().path.c_str(),
                 older.size() > 1 ? (" to " + older.back().path).c_str() : "");
}

void addAnalogyOptions(ArgParser& parser) {
    parser.option("--kappa", "K", "coherence bias, >= 0 (default 2; 0 for filters like blur)")
        .option("--levels", "L", "pyramid levels, 1-5, or 0 (the default): as many as keep the coarsest short side >= 24 px")
        .option("--color", "style|luminance", "output colour from A' (style) or Y from A', I/Q from B")
        .option("--remap", "on|off", "match A's luminance statistics to B's (default on; off for label maps)")
        .option("--structure", "on|off", "carry B's fine structure (faces, thin lines) into B': local tone, B's shapes "
                                         "weighted up, kappa falling at B's edges (default off: the paper's method; "
                                         "most bundled styles turn it on in their style.ini)")
        .option("--pca", "D", "dimensions the ANN index searches in, 4-55 (default " +
                                  std::to_string(AnalogyParams().pca_dims) + ")")
        .option("--ann-eps", "E", "ANN approximation: matches within (1 + E) of the nearest, 0-10 (default " +
                                      formatNumber(AnalogyParams().ann_eps) + ")")
        .option("--ann-leaves", "N", "leaves the ANN search reads at most per pixel, 0 = no limit (default " +
                                         std::to_string(AnalogyParams().ann_leaves) + ")")
        .option("--example-scale", "S", "working size: A's long side at most S times the target's, 0.25-4 (default " +
                                            formatNumber(AnalogyParams().example_scale) + ")")
        .option("--threads", "N", "worker threads, 1-64 (default: all cores); the output does not depend on it");
}

AnalogyParams readAnalogyParams(const ArgParser& parser, const StyleSettings& style) {
    TemporalParams styled;
    applyStyleSettings(style, styled);
    AnalogyParams params = styled.analogy;
    params.kappa = static_cast<float>(parser.number("--kappa", params.kappa, 0.0, 100.0));
    params.levels = parser.integer("--levels", params.levels, 0, kMaxLevels);
    params.example_scale = static_cast<float>(parser.number("--example-scale", params.example_scale, 0.25, 4.0));
    if (parser.has("--color"))
        params.color = parser.choice("--color", {"style", "luminance"}) == "style" ? ColorMode::Style : ColorMode::Luminance;
    params.pca_dims = parser.integer("--pca", params.pca_dims, 4, 55);
    if (parser.has("--remap")) params.remap_luminance = parser.choice("--remap", {"on", "off"}) == "on";
    if (parser.has("--structure")) params.structure = parser.choice("--structure", {"on", "off"}) == "on";
    params.ann_eps = static_cast<float>(parser.number("--ann-eps", params.ann_eps, 0.0, 10.0));
    params.ann_leaves = parser.integer("--ann-leaves", params.ann_leaves, 0, 1000000);
    if (parser.has("--threads")) cv::setNumThreads(parser.integer("--threads", 0, 1, 64));
    return params;
}

void addTemporalOptions(ArgParser& parser) {
    parser.flag("--independent", "every frame alone, without temporal coherence (the baseline)")
        .option("--eps1", "E", "coh below this searches everything, in [0, 1.01] (default 0.3)")
        .option("--eps2", "E", "coh from this up copies the previous match, in [eps1, 1.01] (default 0.8)")
        .option("--tau", "T", "luminance change still counted as unchanged, 0-255 (default 6)")
        .option("--coh-slack", "PX", "change of a neighbour's position relative to a pixel still counted as kept, "
                                     "0-2 px (default 1; 0: the paper's exact rule)")
        .option("--motion-n", "N", "motion and coh neighbourhood, odd 1-9 (default 5: a 31x31 search window)")
        .option("--cuts", "off|auto", "auto (the default): a shot cut found in the frames starts a new shot, as a "
                                      "reset does; off: only a new size does")
        .option("--cut-threshold", "X", "a cut: a frame this many times as far from the one before as the clip's "
                                        "recent frames are, 1.5-100 (default " +
                                            formatNumber(CutParams().threshold) + "; higher finds fewer)");
    addMotionSearchOption(parser);
    addAnalogyOptions(parser);
}

void addMotionSearchOption(ArgParser& parser) {
    parser.option("--motion", "full|coarse-to-fine",
                  "motion search: the whole window at every level (the paper's), or the coarsest level's window and "
                  "finer levels near the coarser motion (default " +
                      std::string(TemporalParams().motion_search == MotionSearch::Full ? "full" : "coarse-to-fine") +
                      ")");
}

MotionSearch readMotionSearch(const ArgParser& parser, MotionSearch fallback) {
    if (!parser.has("--motion")) return fallback;
    return parser.choice("--motion", {"full", "coarse-to-fine"}) == "full" ? MotionSearch::Full
                                                                          : MotionSearch::CoarseToFine;
}

TemporalParams readTemporalParams(const ArgParser& parser, const StyleSettings& style) {
    TemporalParams params;
    applyStyleSettings(style, params);
    params.analogy = readAnalogyParams(parser, style);
    params.temporal = !parser.has("--independent");
    CoherenceThresholds& c = params.coherence;
    c.eps1 = static_cast<float>(parser.number("--eps1", c.eps1, 0.0, 1.01));
    c.eps2 = static_cast<float>(parser.number("--eps2", c.eps2, 0.0, 1.01));
    if (c.eps1 > c.eps2) {
        std::ostringstream message;
        message << "--eps1 must not exceed --eps2, got eps1 " << c.eps1 << " > eps2 " << c.eps2;
        throw UsageError(message.str());
    }
    c.tau = static_cast<float>(parser.number("--tau", c.tau, 0.0, 255.0));
    c.slack_px = parser.integer("--coh-slack", c.slack_px, 0, 2);
    c.n = parser.integer("--motion-n", c.n, 1, 9);
    if (c.n % 2 == 0) throw UsageError("--motion-n must be odd, in [1, 9], got " + std::to_string(c.n));
    params.motion_search = readMotionSearch(parser, params.motion_search);
    params.cuts.enabled = parser.choice("--cuts", {"auto", "off"}) == "auto";
    if (!params.cuts.enabled && parser.has("--cut-threshold"))
        throw UsageError("--cut-threshold sets how cuts are found: not with --cuts off");
    params.cuts.threshold = static_cast<float>(parser.number("--cut-threshold", params.cuts.threshold, 1.5, 100.0));
    return params;
}

void requireTargetSize(const ArgParser& parser, const std::string& path, cv::Size size, int min_side_px,
                       const std::string& needed_by) {
    const bool small = std::min(size.width, size.height) < min_side_px;
    if (!small && size.width <= kMaxTargetSide_px && size.height <= kMaxTargetSide_px) return;
    const std::string limit =
        small ? (parser.has("--size") ? ": " + std::to_string(size.width) + "x" + std::to_string(size.height) : "") +
                    " is smaller than the " + std::to_string(min_side_px) + "x" + std::to_string(min_side_px) +
                    " needed by " + needed_by
              : " is larger than the " + std::to_string(kMaxTargetSide_px) + "x" + std::to_string(kMaxTargetSide_px) +
                    " this tool synthesises";
    if (parser.has("--size")) throw UsageError("--size " + parser.text("--size") + limit);
    throw std::runtime_error(path + ": " + std::to_string(size.width) + "x" + std::to_string(size.height) + limit +
                             (small ? "" : std::string("; scale it down") + (parser.declares("--size") ? " (or use --size)" : "")));
}

cv::Size readSize(const ArgParser& parser, const std::string& option, cv::Size fallback) {
    if (!parser.has(option)) return fallback;
    int width = 0, height = 0;
    parseSize(option, parser.text(option), width, height);
    return {width, height};
}

cv::Size readVideoSize(const ArgParser& parser, const std::string& option, cv::Size input_size,
                       const std::string& input_path) {
    const cv::Size size = readSize(parser, option, input_size);
    if (size.width % 2 == 0 && size.height % 2 == 0) return size;
    const cv::Size even(size.width - size.width % 2, size.height - size.height % 2);
    const std::string even_text = std::to_string(even.width) + "x" + std::to_string(even.height);
    const std::string larger = std::to_string(even.width + 2 * (size.width % 2)) + "x" +
                               std::to_string(even.height + 2 * (size.height % 2));
    if (parser.has(option))
        throw UsageError(option + " " + parser.text(option) + ": video files take even sides only (H.264's 4:2:0 and "
                         "the writer); use " + option + " " + even_text + " or " + larger);
    std::fprintf(stderr, "%s: %dx%d has an odd side; video files take even sides only, so the output is %s "
                         "(%s sets another)\n",
                 input_path.c_str(), size.width, size.height, even_text.c_str(), option.c_str());
    return even;
}

cv::Mat fitInside(const cv::Mat& photo, cv::Size size) {
    const double scale = std::min({1.0, static_cast<double>(size.width) / photo.cols,
                                   static_cast<double>(size.height) / photo.rows});
    if (scale == 1.0) return photo;
    cv::Mat out;
    cv::resize(photo, out, cv::Size(std::max(1, static_cast<int>(std::lround(photo.cols * scale))),
                                    std::max(1, static_cast<int>(std::lround(photo.rows * scale)))),
               0, 0, cv::INTER_AREA);
    return out;
}

cv::Mat fitFrame(const cv::Mat& frame, cv::Size size) {
    if (frame.size() == size) return frame;
    cv::Mat out;
    cv::resize(frame, out, size, 0, 0, cv::INTER_AREA);
    return out;
}

std::vector<cv::Mat> readClip(const std::string& path, int max_frames, cv::Size size) {
    VideoReader reader(path);
    std::vector<cv::Mat> frames;
    cv::Mat frame;
    while (static_cast<int>(frames.size()) < max_frames && reader.read(frame)) {
        for (const std::string& note : reader.takeNotes()) std::fprintf(stderr, "%s\n", note.c_str());
        frames.push_back(size.area() > 0 ? fitFrame(frame, size) : frame.clone());
    }
    return frames;
}

}  // namespace analogies::cli

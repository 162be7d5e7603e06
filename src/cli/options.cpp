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
#include "cli/printable.hpp"
#include "engine/label_map.hpp"
#include "engine/pyramid.hpp"
#include "engine/settings.hpp"
#include "io/image_io.hpp"
#include "io/output_names.hpp"
#include "style/style_folder.hpp"

namespace analogies::cli {
namespace fs = std::filesystem;

void addStyleOptions(ArgParser& parser) {
    parser.file("--a", "A.png", "the unfiltered example A", Dash::Refused)
        .file("--ap", "Ap.png", "the filtered example A' (same size as A)", Dash::Refused)
        .file("--style", "NAME|DIR",
              std::string("a bundled style (analogies styles lists them) or a style folder, "
                          "instead of --a/--ap (default: ") +
                  kDefaultStyle + ")",
              Dash::Refused);
}

void addStyleCacheOption(ArgParser& parser) {
    parser.file("--style-cache", "DIR|off",
                "where prepared styles are kept, so that a style starts at once the next time, or off "
                "(default: $ANALOGIES_CACHE, else $XDG_CACHE_HOME/analogies where it is an absolute path, else "
                "~/.cache/analogies)",
                Dash::Refused);
}

std::string styleCacheFolder(const ArgParser& parser) {
    const std::string folder = parser.has("--style-cache") ? parser.text("--style-cache") : StyleCache::defaultFolder();
    return folder == "off" ? "" : folder;
}

std::unique_ptr<StyleCache> openStyleCache(const ArgParser& parser) {
    const std::string folder = styleCacheFolder(parser);
    if (folder.empty()) return nullptr;
    return std::make_unique<StyleCache>(
        folder, [](const std::string& note) { std::fprintf(stderr, "%s\n", printable(note).c_str()); });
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
    const char* source =
        std::getenv("ANALOGIES_STYLES") && *std::getenv("ANALOGIES_STYLES") ? ", from ANALOGIES_STYLES" : "";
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
                      std::to_string(pair.a_prime.rows) + " but A (" + a_path + ") is " + std::to_string(pair.a.cols) +
                      "x" + std::to_string(pair.a.rows) + ": the example pair must have one size");
    return pair;
}

void addSettingOption(ArgParser& parser, const Setting& setting) {
    parser.option(setting.option(), setting.valueName(), setting.helpText());
}

void readSettingOption(const ArgParser& parser, const Setting& setting, TemporalParams& params) {
    const std::string option = setting.option();
    if (!parser.declares(option) || !parser.has(option)) return;
    try {
        setting.set(params, setting.parse(parser.text(option), option));
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
}

void addSettingOptions(ArgParser& parser, SettingScope scope) {
    for (const Setting& setting : settingsTable())
        if (setting.scope == SettingScope::Stills || setting.scope == scope) addSettingOption(parser, setting);
}

TemporalParams readSettingOptions(const ArgParser& parser, const StyleSettings& style) {
    TemporalParams params;
    applyStyleSettings(style, params);
    for (const Setting& setting : settingsTable()) readSettingOption(parser, setting, params);
    if (const std::string broken = brokenRule(params); !broken.empty()) throw UsageError(broken);
    return params;
}

namespace {

void addThreadsOption(ArgParser& parser) {
    parser.option("--threads", "N", "worker threads, 1-64 (default: all cores); the output does not depend on it");
}

int readThreadsOption(const ArgParser& parser) { return parser.integer("--threads", 0, 1, 64); }

}  // namespace

void addAnalogyOptions(ArgParser& parser) {
    addSettingOptions(parser, SettingScope::Stills);
    addThreadsOption(parser);
}

AnalogyParams readAnalogyParams(const ArgParser& parser, const StyleSettings& style) {
    AnalogyParams params = readSettingOptions(parser, style).analogy;
    params.threads = readThreadsOption(parser);
    return params;
}

void addTemporalOptions(ArgParser& parser) {
    parser.flag("--independent", "every frame alone, without temporal coherence (the baseline)");
    addSettingOptions(parser, SettingScope::Video);
    addThreadsOption(parser);
}

TemporalParams readTemporalParams(const ArgParser& parser, const StyleSettings& style) {
    TemporalParams params = readSettingOptions(parser, style);
    params.analogy.threads = readThreadsOption(parser);
    params.temporal = !parser.has("--independent");
    const std::string threshold = setting("cut_threshold").option();
    if (!params.cuts.enabled && parser.has(threshold))
        throw UsageError(threshold + " sets how cuts are found: not with " + setting("cuts").option() + " off");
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
    throw std::runtime_error(
        path + ": " + std::to_string(size.width) + "x" + std::to_string(size.height) + limit +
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
    const std::string larger =
        std::to_string(even.width + 2 * (size.width % 2)) + "x" + std::to_string(even.height + 2 * (size.height % 2));
    if (parser.has(option))
        throw UsageError(option + " " + parser.text(option) +
                         ": video files take even sides only (H.264's 4:2:0 and "
                         "the writer); use " +
                         option + " " + even_text + " or " + larger);
    std::fprintf(stderr,
                 "%s: %dx%d has an odd side; video files take even sides only, so the output is %s "
                 "(%s sets another)\n",
                 printable(input_path).c_str(), size.width, size.height, even_text.c_str(), option.c_str());
    return even;
}

cv::Size defaultWorkingSize(cv::Size output_size) {
    if (std::max(output_size.width, output_size.height) <= kDefaultWorkingSide_px) return output_size;
    return evenSizeWithLongSide(output_size, kDefaultWorkingSide_px);
}

cv::Mat fitInside(const cv::Mat& photo, cv::Size size) {
    const double scale =
        std::min({1.0, static_cast<double>(size.width) / photo.cols, static_cast<double>(size.height) / photo.rows});
    if (scale == 1.0) return photo;
    cv::Mat out;
    cv::resize(photo, out,
               cv::Size(std::max(1, static_cast<int>(std::lround(photo.cols * scale))),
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

}  // namespace analogies::cli

// Options the subcommands share: the example pair and the synthesis parameters.
#pragma once
#include <opencv2/core.hpp>
#include <memory>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "engine/params.hpp"
#include "engine/settings.hpp"
#include "engine/pyramid.hpp"
#include "engine/temporal_synthesizer.hpp"
#include "style/style_cache.hpp"
#include "style/style_settings.hpp"

namespace analogies::cli {

constexpr const char* kDefaultStyle = "oil";

struct StylePair {
    cv::Mat a, a_prime;  // BGR 8-bit, same size
    std::string a_path, a_prime_path;
    std::string dir;         // the style folder; empty for --a/--ap
    StyleSettings settings;  // its style.ini; empty for --a/--ap
};

// --a, --ap, --style
void addStyleOptions(ArgParser& parser);
// The pair named by --a/--ap, or --style (the default style when neither is given).
StylePair loadStyle(const ArgParser& parser);
// --style's folder: a bundled name, or a path to a style folder. Throws UsageError for an unknown
// name (listing the bundled ones), IoError for a folder that is not a style.
std::string styleDir(const std::string& name_or_path);

// --style-cache DIR|off
void addStyleCacheOption(ArgParser& parser);
// The folder of prepared style models it names (default StyleCache::defaultFolder()), or "" for
// off or where there is none: an output of the command (FileRoles), as it may be created.
std::string styleCacheFolder(const ArgParser& parser);
// The cache in that folder, or null. Its notes go to stderr.
std::unique_ptr<StyleCache> openStyleCache(const ArgParser& parser);

// The option of one setting (engine/settings.hpp), and its value over `params` where it is given
// (UsageError for a bad one).
void addSettingOption(ArgParser& parser, const Setting& setting);
void readSettingOption(const ArgParser& parser, const Setting& setting, TemporalParams& params);
// Every setting of `scope`, and of SettingScope::Stills, as an option.
void addSettingOptions(ArgParser& parser, SettingScope scope);
// The defaults, the style's settings over them, then every setting option given over those;
// UsageError where the result breaks a rule between settings.
TemporalParams readSettingOptions(const ArgParser& parser, const StyleSettings& style);

// The Stills settings and --threads.
void addAnalogyOptions(ArgParser& parser);
// Reads them over the style's settings (an option given wins), with --threads as the
// synthesizer's worker count (the output does not depend on it).
AnalogyParams readAnalogyParams(const ArgParser& parser, const StyleSettings& style = {});

// --independent, the Video settings, and the analogy options.
void addTemporalOptions(ArgParser& parser);
TemporalParams readTemporalParams(const ArgParser& parser, const StyleSettings& style = {});

// The largest target this tool synthesises (memory and time grow with it; example pairs are
// scaled to their working size instead), and the smallest: one pyramid level whose short side
// is kMinCoarsestSide_px. Outside them: UsageError naming --size where that set the size, else
// std::runtime_error naming `path` (for a large one suggesting --size where the command has it).
// `min_side_px` and `needed_by` raise the smallest for a measure that needs more.
constexpr int kMaxTargetSide_px = 4096;
void requireTargetSize(const ArgParser& parser, const std::string& path, cv::Size size,
                       int min_side_px = kMinCoarsestSide_px, const std::string& needed_by = "the synthesis");

// --size WxH, or `fallback` where it is not given.
cv::Size readSize(const ArgParser& parser, const std::string& option, cv::Size fallback);
// The size of a video to write: --size (`option`), which must be even (UsageError: H.264's 4:2:0
// and OpenCV's writer take even sides only), or the input's, rounded down to even sides and said
// once on stderr where it is odd.
cv::Size readVideoSize(const ArgParser& parser, const std::string& option, cv::Size input_size,
                       const std::string& input_path);

// The working size `video` synthesises at for an output of this size where --size is not given:
// the output's, scaled down to kDefaultWorkingSide_px on its long side where it is longer, with even
// sides (the detail of larger outputs comes from the painting: DetailUpsampler).
constexpr int kDefaultWorkingSide_px = 640;
cv::Size defaultWorkingSize(cv::Size output_size);

// The frame scaled to `size` (area averaging), or itself where it has that size already.
cv::Mat fitFrame(const cv::Mat& frame, cv::Size size);
// A photo scaled down (area averaging) to fit inside `size`, keeping its aspect ratio.
cv::Mat fitInside(const cv::Mat& photo, cv::Size size);
}  // namespace analogies::cli

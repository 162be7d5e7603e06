// Options the subcommands share: the example pair and the synthesis parameters.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "engine/params.hpp"
#include "engine/temporal_synthesizer.hpp"

namespace analogies::cli {

constexpr const char* kDefaultStyle = "pastel";

struct StylePair {
    cv::Mat a, a_prime;  // BGR 8-bit, same size
    std::string a_path, a_prime_path;
};

// --a, --ap, --style
void addStyleOptions(ArgParser& parser);
// The pair named by --a/--ap, or the bundled --style (the default style when neither is given).
StylePair loadStyle(const ArgParser& parser);
// Folder of a bundled style; throws UsageError for an unknown name, listing the known ones.
std::string bundledStyleDir(const std::string& name);

// --kappa, --levels, --color, --remap, --pca, --threads
void addAnalogyOptions(ArgParser& parser);
// Reads them, and applies --threads to OpenCV's pool (output does not depend on it).
AnalogyParams readAnalogyParams(const ArgParser& parser);

// --independent, --eps1, --eps2, --tau, --motion-n, and the analogy options
void addTemporalOptions(ArgParser& parser);
TemporalParams readTemporalParams(const ArgParser& parser);

// The largest target this tool synthesises (memory and time grow with it; example pairs are
// scaled to their working size instead). Throws std::runtime_error naming `path` beyond it.
constexpr int kMaxTargetSide_px = 4096;
void requireTargetSize(const std::string& path, cv::Size size);

// --size WxH, or `fallback` where it is not given.
cv::Size readSize(const ArgParser& parser, const std::string& option, cv::Size fallback);
// The frame scaled to `size` (area averaging), or itself where it has that size already.
cv::Mat fitFrame(const cv::Mat& frame, cv::Size size);
// Up to `max_frames` frames of a clip, each scaled to `size` (an empty size keeps theirs).
std::vector<cv::Mat> readClip(const std::string& path, int max_frames, cv::Size size);

}  // namespace analogies::cli

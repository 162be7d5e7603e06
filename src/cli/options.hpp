// Options the subcommands share: the example pair and the synthesis parameters.
#pragma once
#include <opencv2/core.hpp>
#include <string>

#include "cli/args.hpp"
#include "engine/params.hpp"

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

}  // namespace analogies::cli

#include "cli/options.hpp"

#include <cstdlib>
#include <filesystem>

#include "engine/pyramid.hpp"
#include "io/image_io.hpp"

namespace analogies::cli {
namespace fs = std::filesystem;
namespace {

fs::path stylesRoot() {
    const char* env = std::getenv("ANALOGIES_STYLES");
    return env && *env ? fs::path(env) : fs::path(ANALOGIES_STYLES_DIR);
}

}  // namespace

void addStyleOptions(ArgParser& parser) {
    parser.option("--a", "A.png", "the unfiltered example A")
        .option("--ap", "Ap.png", "the filtered example A' (same size as A)")
        .option("--style", "NAME", std::string("a bundled style instead of --a/--ap (default: ") + kDefaultStyle + ")");
}

std::string bundledStyleDir(const std::string& name) {
    const fs::path dir = stylesRoot() / name;
    std::error_code ec;
    if (name.find('/') == std::string::npos && fs::exists(dir / "A.png", ec)) return dir.string();
    std::string known;
    for (const auto& entry : fs::directory_iterator(stylesRoot(), ec))
        if (fs::exists(entry.path() / "A.png", ec)) known += (known.empty() ? "" : ", ") + entry.path().filename().string();
    throw UsageError("unknown style '" + name + "' (bundled: " + (known.empty() ? "none found" : known) + ")");
}

StylePair loadStyle(const ArgParser& parser) {
    const bool a = parser.has("--a"), ap = parser.has("--ap");
    if (a != ap) throw UsageError("--a and --ap go together: give both, or --style NAME");
    if (a && parser.has("--style")) throw UsageError("give either --a/--ap or --style, not both");
    std::string a_path = parser.text("--a"), ap_path = parser.text("--ap");
    if (!a) {
        const std::string dir = bundledStyleDir(parser.text("--style", kDefaultStyle));
        a_path = dir + "/A.png";
        ap_path = dir + "/Ap.png";
    }
    StylePair pair{readImage(a_path), readImage(ap_path), a_path, ap_path};
    if (pair.a.size() != pair.a_prime.size())
        throw UsageError(ap_path + ": A' is " + std::to_string(pair.a_prime.cols) + "x" +
                         std::to_string(pair.a_prime.rows) + " but A (" + a_path + ") is " +
                         std::to_string(pair.a.cols) + "x" + std::to_string(pair.a.rows) +
                         ": the example pair must have one size");
    return pair;
}

void addAnalogyOptions(ArgParser& parser) {
    parser.option("--kappa", "K", "coherence bias, >= 0 (default 2; 0 for filters like blur)")
        .option("--levels", "L", "pyramid levels, 1-5 (default: coarsest short side >= 24 px)")
        .option("--color", "style|luminance", "output colour from A' (style) or Y from A', I/Q from B")
        .option("--remap", "on|off", "match A's luminance statistics to B's (default on; off for label maps)")
        .option("--pca", "D", "dimensions the ANN index searches in, 4-55 (default 20)")
        .option("--threads", "N", "worker threads, 1-64 (default: all cores); the output does not depend on it");
}

AnalogyParams readAnalogyParams(const ArgParser& parser) {
    AnalogyParams params;
    params.kappa = static_cast<float>(parser.number("--kappa", params.kappa, 0.0, 100.0));
    params.levels = parser.integer("--levels", 0, 1, kMaxLevels);
    params.color = parser.choice("--color", {"style", "luminance"}) == "style" ? ColorMode::Style : ColorMode::Luminance;
    params.pca_dims = parser.integer("--pca", params.pca_dims, 4, 55);
    params.remap_luminance = parser.choice("--remap", {"on", "off"}) == "on";
    if (parser.has("--threads")) cv::setNumThreads(parser.integer("--threads", 0, 1, 64));
    return params;
}

}  // namespace analogies::cli

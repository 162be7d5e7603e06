// analogies image: one still through Image Analogies.
#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/printable.hpp"
#include "engine/image_analogy.hpp"
#include "io/file_roles.hpp"
#include "io/image_io.hpp"

namespace analogies::cli {
namespace {

// The source map as a 16-bit PNG: red = x, green = y of the A' pixel each B' pixel copied.
cv::Mat sourceMapImage(const cv::Mat& source_map) {
    cv::Mat image(source_map.size(), CV_16UC3);
    for (int y = 0; y < image.rows; ++y)
        for (int x = 0; x < image.cols; ++x) {
            const cv::Vec2i s = source_map.at<cv::Vec2i>(y, x);
            image.at<cv::Vec3w>(y, x) = {0, static_cast<ushort>(s[1]), static_cast<ushort>(s[0])};
        }
    return image;
}

}  // namespace

int runImage(const std::vector<std::string>& args) {
    ArgParser parser("analogies image (--a A.png --ap Ap.png | --style NAME) --b B.png -o out.png [options]",
                     "Learns the filter that turns A into A' and applies it to B.");
    addStyleOptions(parser);
    parser.file("--b", "B.png", "the image to stylize", Dash::Refused)
        .file("-o", "out.png", "where to write B'", Dash::Refused);
    addAnalogyOptions(parser);
    addStyleCacheOption(parser);
    parser.file("--save-source-map", "map.png", "also write s: 16-bit PNG, red = x, green = y in A'", Dash::Refused);
    if (!parser.parse(args)) return 0;
    const std::string b_path = parser.required("--b"), out_path = parser.required("-o");
    const StylePair style = loadStyle(parser);
    // The inputs before the checks, whose notes (a partial file left beside an output) would be
    // said twice where `analogies` hands a format it does not read to analogies-full.
    const cv::Mat b = readImage(b_path);
    FileRoles()
        .input("--b", b_path)
        .style(style.dir, style.a_path, style.a_prime_path)
        .output("-o", out_path, OutputKind::Image)
        .output("--style-cache", styleCacheFolder(parser), OutputKind::Inside)
        .output("--save-source-map", parser.text("--save-source-map"), OutputKind::Image)
        .check();
    if (parser.has("--save-source-map"))
        requireExactFormat(
            "--save-source-map", parser.text("--save-source-map"),
            {"the source map's coordinates in A'", std::max(style.a_prime.cols, style.a_prime.rows) - 1});
    const AnalogyParams params = readAnalogyParams(parser, style.settings);
    requireTargetSize(parser, b_path, b.size());

    const std::unique_ptr<StyleCache> cache = openStyleCache(parser);
    AnalogyResult result;
    try {
        result = synthesizeImage(style.a, style.a_prime, b, params, cache.get());
    } catch (const InputError& e) {
        const bool target = e.subject == InputError::Subject::Target;
        throw std::runtime_error((target ? b_path : style.a_path) + ": " + e.what());
    }
    writeImage(out_path, result.output);
    if (parser.has("--save-source-map"))
        writeImage(parser.text("--save-source-map"), sourceMapImage(result.source_map));
    std::printf("%s: %dx%d, %zu levels, %.0f ms (example pair %.0f ms, %s), %.0f%% of pixels from coherence\n",
                printable(out_path).c_str(), b.cols, b.rows, result.stats.levels.size(), result.stats.total_ms,
                result.stats.build_ms, result.stats.model_loaded ? "from the style cache" : "prepared",
                100.0 * result.stats.coherentShare());
    return 0;
}

}  // namespace analogies::cli

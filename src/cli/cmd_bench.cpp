// analogies bench: speed, measured inside the product (medians over many runs, with the spread).
#include <cstdio>
#include <string>

#include "cli/commands.hpp"
#include "cli/install_paths.hpp"
#include "cli/options.hpp"
#include "cli/summary.hpp"
#include "engine/image_analogy.hpp"
#include "io/file_roles.hpp"
#include "io/image_io.hpp"

namespace analogies::cli {
namespace {

int benchImage(const std::vector<std::string>& args) {
    ArgParser parser("analogies bench image [options]",
                     "Times whole still-image syntheses (example pair preparation included) and prints\n"
                     "the median, min and max per stage over --runs runs.");
    addStyleOptions(parser);
    parser.file("--b", "B.png", "target image (default: the demo clip's first frame, recordings/demo.png)", Dash::Refused)
        .option("--size", "WxH", "target size (default 320x240)")
        .option("--example-size", "WxH", "example pair size (default: the target size)")
        .option("--runs", "N", "number of runs, 1-1000 (default 20)");
    addAnalogyOptions(parser);
    addStyleCacheOption(parser);
    if (!parser.parse(args)) return 0;
    int width = 320, height = 240;
    if (parser.has("--size")) parseSize("--size", parser.text("--size"), width, height);
    int ex_width = width, ex_height = height;
    if (parser.has("--example-size")) parseSize("--example-size", parser.text("--example-size"), ex_width, ex_height);
    const int runs = parser.integer("--runs", 20, 1, 1000);
    const StylePair style = loadStyle(parser);
    const AnalogyParams params = readAnalogyParams(parser, style.settings);
    const std::string b_path = parser.has("--b") ? parser.text("--b") : demoStill();
    FileRoles().input("--b", b_path).output("--style-cache", styleCacheFolder(parser), OutputKind::Inside).check();
    const cv::Mat b = fitFrame(readImage(b_path), {width, height});
    const cv::Mat a = fitFrame(style.a, {ex_width, ex_height}), ap = fitFrame(style.a_prime, {ex_width, ex_height});

    std::vector<double> build, synthesis, total;
    std::vector<std::vector<double>> per_level;
    const std::unique_ptr<StyleCache> style_cache = openStyleCache(parser);
    AnalogyResult last;
    int loaded = 0;
    for (int run = 0; run < runs; ++run) {
        last = synthesizeImage(a, ap, b, params, style_cache.get());
        loaded += last.stats.model_loaded;
        build.push_back(last.stats.build_ms);
        synthesis.push_back(last.stats.synthesis_ms);
        total.push_back(last.stats.total_ms);
        per_level.resize(last.stats.levels.size());
        for (size_t l = 0; l < last.stats.levels.size(); ++l) per_level[l].push_back(last.stats.levels[l].synthesis_ms);
        std::fprintf(stderr, "\rrun %d/%d", run + 1, runs);
    }
    std::fprintf(stderr, "\n");
    std::printf("bench image: target %dx%d, example pair %dx%d, %zu levels, %d runs, %d threads, kappa %.1f\n",
                width, height, ex_width, ex_height, per_level.size(), runs, workerCount(params.threads), params.kappa);
    std::printf("%s\n", summaryHeader("ms").c_str());
    std::printf("%s\n", summaryRow("example pair (features, PCA, index)", summarize(build)).c_str());
    std::printf("(the example pair came from the style cache in %d of %d runs)\n", loaded, runs);
    for (size_t l = 0; l < per_level.size(); ++l) {
        const cv::Size s = last.stats.levels[l].size;
        const std::string name = "level " + std::to_string(l + 1) + " (" + std::to_string(s.width) + "x" +
                                 std::to_string(s.height) + ")";
        std::printf("%s\n", summaryRow(name, summarize(per_level[l])).c_str());
    }
    std::printf("%s\n", summaryRow("synthesis (all levels)", summarize(synthesis)).c_str());
    if (per_level.size() > 1 && loaded < runs)
        std::printf("(where the example pair is prepared, levels 1 to %zu are synthesised while level %zu's index is "
                    "built)\n", per_level.size() - 1, per_level.size());
    std::printf("%s\n", summaryRow("whole frame", summarize(total)).c_str());
    std::printf("coherence share %.1f %%, peak RSS %.0f MiB\n", 100.0 * last.stats.coherentShare(), peakRssMiB());
    return 0;
}

}  // namespace

int runBench(const std::vector<std::string>& args) {
    if (args.empty() || args[0] == "--help") {
        std::printf("usage: analogies bench image|video|quality|compare [options]   (analogies bench image --help)\n");
        return args.empty() ? 2 : 0;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "image") return benchImage(rest);
    if (args[0] == "video") return benchVideo(rest);
    if (args[0] == "quality") return benchQuality(rest);
    if (args[0] == "compare") return benchCompare(rest);
    throw UsageError("unknown benchmark '" + args[0] + "' (known: image, video, quality, compare)");
}

}  // namespace analogies::cli

// analogies bench video: steady-state speed of the temporal synthesizer on a clip, as a ratio
// against --independent on the same frames in the same process, and against a saved baseline.
#include <cstdio>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include "cli/bench_baseline.hpp"
#include "cli/commands.hpp"
#include "cli/install_paths.hpp"
#include "cli/options.hpp"
#include "cli/video_options.hpp"
#include "cli/summary.hpp"
#include "engine/temporal_synthesizer.hpp"
#include "io/file_roles.hpp"

namespace analogies::cli {
namespace {

constexpr int kWarmupFrames = 3;

struct ClipTiming {
    std::vector<double> total, motion, synthesis;
    std::vector<std::vector<double>> level_ms;
    std::array<double, kPixelModes> modes{};
    FrameStats first;
    std::vector<int> cuts;  // frames where a shot cut was found
    int steady = 0;
    double modeShare(PixelMode m) const { return steady ? modes[static_cast<int>(m)] / steady : 0.0; }
};

// `count` frames of the clip, looped forwards then backwards so that no frame jumps; the
// first kWarmupFrames are left out of the figures.
ClipTiming timeClip(const std::vector<cv::Mat>& frames, const StylePair& style, const TemporalParams& params, int count,
                    const char* label, StyleModelStore* store) {
    TemporalSynthesizer synthesizer(style.a, style.a_prime, params, store);
    ClipTiming timing;
    for (int t = 0; t < count; ++t) {
        const int period = 2 * static_cast<int>(frames.size()) - 2;
        const int k = period > 0 ? t % period : 0;
        const FrameStats stats = synthesizer.process(frames[k < static_cast<int>(frames.size()) ? k : period - k]).stats;
        std::fprintf(stderr, "\r%s frame %d/%d", label, t + 1, count);
        if (t == 0) timing.first = stats;
        if (stats.cut) timing.cuts.push_back(t);
        if (t < kWarmupFrames) continue;
        timing.total.push_back(stats.total_ms);
        timing.motion.push_back(stats.motion_ms);
        timing.synthesis.push_back(stats.synthesis_ms);
        timing.level_ms.resize(stats.levels.size());
        for (size_t l = 0; l < stats.levels.size(); ++l) timing.level_ms[l].push_back(stats.levels[l].synthesis_ms);
        for (int m = 0; m < kPixelModes; ++m) timing.modes[m] += stats.modeShare(static_cast<PixelMode>(m));
        ++timing.steady;
    }
    std::fprintf(stderr, "\n");
    return timing;
}

std::string today() {
    char text[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M", std::localtime(&now));
    return text;
}

// A shot's first frame, by a new synthesizer each time, with its style model from `store`
// (the timed run has kept it there) or, with none, prepared.
void printFirstFrames(const cv::Mat& frame, const StylePair& style, const TemporalParams& params,
                      StyleModelStore* store, int samples) {
    std::vector<double> total, model;
    bool loaded = true;
    for (int k = 0; k < samples; ++k) {
        const FrameStats stats = TemporalSynthesizer(style.a, style.a_prime, params, store).process(frame).stats;
        total.push_back(stats.total_ms);
        model.push_back(stats.build_ms);
        loaded = loaded && stats.model_loaded;
    }
    const Summary t = summarize(total), m = summarize(model);
    std::printf("first frame of a shot, style model %s: %.1f ms median (min %.1f, max %.1f), of which the model "
                "%.1f ms (%d samples)\n", loaded ? "from the style cache" : "prepared", t.median, t.min, t.max,
                m.median, samples);
}

// A shot cut in a running synthesizer (reset, same size): the style model stays in memory, so
// its first frame is synthesis alone.
void printShotCuts(const cv::Mat& frame, const StylePair& style, const TemporalParams& params, int samples) {
    TemporalSynthesizer synthesizer(style.a, style.a_prime, params);
    synthesizer.process(frame);
    std::vector<double> total;
    for (int k = 0; k < samples; ++k) {
        synthesizer.reset();
        total.push_back(synthesizer.process(frame).stats.total_ms);
    }
    const Summary t = summarize(total);
    std::printf("first frame after a shot cut, style model kept in memory: %.1f ms median (min %.1f, max %.1f; "
                "%d samples)\n", t.median, t.min, t.max, samples);
}

}  // namespace

int benchVideo(const std::vector<std::string>& args) {
    ArgParser parser("analogies bench video [options]",
                     "Times the temporal synthesizer frame by frame on a clip (looped where it is shorter\n"
                     "than --frames) and prints per-stage medians, min and max over the steady state (every\n"
                     "frame after the first three), the mode shares and peak memory; then the same frames with\n"
                     "--independent in this process, and the ratio of the two medians, and with --baseline the\n"
                     "ratio against a run saved by --save-baseline.");
    addStyleOptions(parser);
    parser.file("-i", "CLIP", "the clip (default: the bundled demo clip, recordings/demo.mp4; - reads y4m from stdin)", Dash::Stdio)
        .option("--size", "WxH", "frame size (default 320x240)")
        .option("--frames", "N", "frames to time, 4-100000 (default 100)")
        .option("--independent-frames", "N", "frames of the --independent run, 0 (none) or 4-100000 (default 10)")
        .option("--first-frames", "N", "first frames timed, N each: new synthesizers with the style model prepared "
                                       "and from the style cache, and shot cuts in one, 0-100 (default 3)")
        .file("--save-baseline", "FILE", "save this run's figures, for --baseline later (key=value lines)",
              Dash::Refused)
        .file("--baseline", "FILE", "print the ratio against a saved run", Dash::Refused);
    addTemporalOptions(parser);
    addStyleCacheOption(parser);
    if (!parser.parse(args)) return 0;
    const std::string clip = parser.has("-i") ? parser.text("-i") : demoClip();
    const cv::Size size = readSize(parser, "--size", {320, 240});
    const int count = parser.integer("--frames", 100, 4, 100000);
    const int independent_count = parser.integer("--independent-frames", 10, 0, 100000);
    const int first_frames = parser.integer("--first-frames", 3, 0, 100);
    if (independent_count > 0 && independent_count < 4) throw UsageError("--independent-frames takes 0 or 4-100000");
    const StylePair style = loadStyle(parser);
    const TemporalParams params = readTemporalParams(parser, style.settings);
    FileRoles()
        .input("-i", clip)
        .output("--save-baseline", parser.text("--save-baseline"), OutputKind::Text)
        .output("--style-cache", styleCacheFolder(parser), OutputKind::Inside)
        .check();
    const std::optional<BenchBaseline> baseline =
        parser.has("--baseline") ? std::optional<BenchBaseline>(readBenchBaseline(parser.text("--baseline"))) : std::nullopt;

    const std::vector<cv::Mat> frames = readClip(clip, count, size);
    const std::unique_ptr<StyleCache> style_cache = openStyleCache(parser);
    const ClipTiming timing =
        timeClip(frames, style, params, count, params.temporal ? "temporal" : "independent", style_cache.get());
    std::printf("bench video: %s at %dx%d, %d frames (%d steady), %d threads, %s\n", clip.c_str(), size.width,
                size.height, count, timing.steady, workerCount(params.analogy.threads), params.temporal ? "temporal" : "independent");
    std::printf("%s\n", summaryHeader("ms").c_str());
    std::printf("%s\n", summaryRow("motion (all levels)", summarize(timing.motion)).c_str());
    for (size_t l = 0; l < timing.level_ms.size(); ++l)
        std::printf("%s\n", summaryRow("synthesis level " + std::to_string(l + 1), summarize(timing.level_ms[l])).c_str());
    std::printf("%s\n", summaryRow("synthesis (all levels)", summarize(timing.synthesis)).c_str());
    const Summary frame = summarize(timing.total);
    std::printf("%s\n", summaryRow("whole frame", frame).c_str());
    std::printf("first frame %.1f ms, of which the style model %.1f ms (%s; one sample)\n", timing.first.total_ms,
                timing.first.build_ms, timing.first.model_loaded ? "from the style cache" : "prepared");
    if (first_frames > 0) {
        printFirstFrames(frames.front(), style, params, nullptr, first_frames);
        if (style_cache) printFirstFrames(frames.front(), style, params, style_cache.get(), first_frames);
        printShotCuts(frames.front(), style, params, first_frames);
    }
    std::printf("steady state %.1f fps (median), modes copy %.1f%% shortcut %.1f%% full %.1f%%, peak RSS %.0f MiB\n",
                1000.0 / frame.median, 100 * timing.modeShare(PixelMode::Copy),
                100 * timing.modeShare(PixelMode::Shortcut),
                100 * (timing.modeShare(PixelMode::Full) + timing.modeShare(PixelMode::FirstFrame)), peakRssMiB());
    std::printf("found %s%s\n", shotCutsNote(timing.cuts).c_str(),
                timing.cuts.empty() ? "" : " (each synthesised as a first frame, in the figures above)");

    BenchBaseline run;
    run.fields = {{"saved", today()},
                  {"clip", clip},
                  {"size", std::to_string(size.width) + "x" + std::to_string(size.height)},
                  {"style", style.dir.empty() ? style.a_prime_path : style.dir},
                  {"frames", std::to_string(count)},
                  {"median_ms", formatNumber(frame.median)},
                  {"min_ms", formatNumber(frame.min)},
                  {"max_ms", formatNumber(frame.max)},
                  {"first_frame_ms", formatNumber(timing.first.total_ms)},
                  {"copy", formatNumber(timing.modeShare(PixelMode::Copy))}};
    if (params.temporal && independent_count > 0) {
        TemporalParams independent = params;
        independent.temporal = false;
        const Summary alone =
            summarize(timeClip(frames, style, independent, independent_count, "independent", style_cache.get()).total);
        std::printf("against --independent (the same frames, this process, %d steady): %.1f ms vs %.1f ms median: "
                    "%.3fx the time (%.1fx as fast; min %.1f, max %.1f ms)\n",
                    independent_count - kWarmupFrames, frame.median, alone.median, frame.median / alone.median,
                    alone.median / frame.median, alone.min, alone.max);
        run.fields.emplace_back("independent_median_ms", formatNumber(alone.median));
    }
    if (baseline) {
        std::printf("against %s (saved %s): %.1f ms vs %.1f ms median: %.3fx the time (its min %.1f, max %.1f ms)\n",
                    parser.text("--baseline").c_str(), baseline->text("saved").c_str(), frame.median,
                    baseline->number("median_ms"), frame.median / baseline->number("median_ms"),
                    baseline->number("min_ms"), baseline->number("max_ms"));
        for (const char* key : {"clip", "size", "style", "frames"})
            if (baseline->text(key) != run.text(key))
                std::printf("  note: the baseline's %s was %s, this run's is %s\n", key, baseline->text(key).c_str(),
                            run.text(key).c_str());
    }
    if (parser.has("--save-baseline")) writeBenchBaseline(parser.text("--save-baseline"), run);
    return 0;
}

}  // namespace analogies::cli

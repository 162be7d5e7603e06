// analogies bench video: steady-state speed of the temporal synthesizer on a clip.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/install_paths.hpp"
#include "cli/options.hpp"
#include "cli/summary.hpp"
#include "engine/temporal_synthesizer.hpp"

namespace analogies::cli {

int benchVideo(const std::vector<std::string>& args) {
    ArgParser parser("analogies bench video [options]",
                     "Times the temporal synthesizer frame by frame on a clip (looped where it is shorter\n"
                     "than --frames) and prints per-stage medians, min and max over the steady state (every\n"
                     "frame after the first three), the mode shares and peak memory.");
    addStyleOptions(parser);
    parser.option("-i", "CLIP", "the clip (default: ../shared/data/video/vtest.avi)")
        .option("--size", "WxH", "frame size (default 320x240)")
        .option("--frames", "N", "frames to time, 4-100000 (default 100)");
    addTemporalOptions(parser);
    if (!parser.parse(args)) return 0;
    const std::string clip = parser.has("-i") ? parser.text("-i") : sharedDataDir("-i CLIP") + "/video/vtest.avi";
    const cv::Size size = readSize(parser, "--size", {320, 240});
    const int count = parser.integer("--frames", 100, 4, 100000);
    const StylePair style = loadStyle(parser);
    const TemporalParams params = readTemporalParams(parser, style.settings);

    const std::vector<cv::Mat> frames = readClip(clip, count, size);
    TemporalSynthesizer synthesizer(style.a, style.a_prime, params);
    std::vector<double> total, motion, synthesis;
    std::vector<std::vector<double>> level_ms;
    std::array<double, kPixelModes> modes{};
    const int warmup = 3;
    FrameStats last, first;
    for (int t = 0; t < count; ++t) {
        // Looping plays the clip forwards then backwards, so that no frame jumps.
        const int period = 2 * static_cast<int>(frames.size()) - 2;
        const int k = period > 0 ? t % period : 0;
        const cv::Mat& frame = frames[k < static_cast<int>(frames.size()) ? k : period - k];
        last = synthesizer.process(frame).stats;
        std::fprintf(stderr, "\rframe %d/%d", t + 1, count);
        if (t == 0) first = last;
        if (t < warmup) continue;
        total.push_back(last.total_ms);
        motion.push_back(last.motion_ms);
        synthesis.push_back(last.synthesis_ms);
        level_ms.resize(last.levels.size());
        for (size_t l = 0; l < last.levels.size(); ++l) level_ms[l].push_back(last.levels[l].synthesis_ms);
        for (int m = 0; m < kPixelModes; ++m) modes[m] += last.modeShare(static_cast<PixelMode>(m));
    }
    std::fprintf(stderr, "\n");
    const int steady = count - warmup;
    std::printf("bench video: %s at %dx%d, %d frames (%d steady), %d threads, %s\n", clip.c_str(), size.width,
                size.height, count, steady, cv::getNumThreads(), params.temporal ? "temporal" : "independent");
    std::printf("%s\n", summaryHeader("ms").c_str());
    std::printf("%s\n", summaryRow("motion (all levels)", summarize(motion)).c_str());
    for (size_t l = 0; l < level_ms.size(); ++l)
        std::printf("%s\n", summaryRow("synthesis level " + std::to_string(l + 1), summarize(level_ms[l])).c_str());
    std::printf("%s\n", summaryRow("synthesis (all levels)", summarize(synthesis)).c_str());
    const Summary frame = summarize(total);
    std::printf("%s\n", summaryRow("whole frame", frame).c_str());
    std::printf("first frame %.1f ms, of which the style model %.1f ms (one sample)\n", first.total_ms,
                first.build_ms);
    std::printf("steady state %.1f fps (median), modes copy %.1f%% shortcut %.1f%% full %.1f%%, peak RSS %.0f MiB\n",
                1000.0 / frame.median, 100 * modes[static_cast<int>(PixelMode::Copy)] / steady,
                100 * modes[static_cast<int>(PixelMode::Shortcut)] / steady,
                100 * (modes[static_cast<int>(PixelMode::Full)] + modes[static_cast<int>(PixelMode::FirstFrame)]) / steady,
                peakRssMiB());
    return 0;
}

}  // namespace analogies::cli

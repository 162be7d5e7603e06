#include "engine/image_analogy.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <opencv2/imgproc.hpp>

#include "engine/best_match.hpp"
#include "engine/color.hpp"
#include "engine/pyramid.hpp"

namespace analogies {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Synthesises B'_l in scan-line order. target.filtered must start as a copy of B_l: a clamped
// causal read that falls on a pixel not yet synthesised (top rows) then sees B_l's value there.
//
// Rows run as a wavefront: pixel (x, y) reads only rows above up to column x + 2, so row y may
// proceed once row y - 1 is three pixels ahead of it. Every pixel sees exactly what the plain
// scan would have given it, whatever the number of threads. Workers claim rows in order, so the
// row a worker waits on is always held by a running worker (no deadlock on one thread).
void synthesizeLevel(const SourceLevel& source, LevelPlanes& target, cv::Mat& source_map,
                     float coherence_factor, LevelStats& stats) {
    const auto start = Clock::now();
    const int w = target.unfiltered.cols, h = target.unfiltered.rows;
    source_map.create(h, w, CV_32S);
    source_map.setTo(-1);
    const float* a_filtered = source.filtered.ptr<float>();
    std::vector<std::atomic<int>> done(h);  // pixels finished in each row
    for (auto& d : done) d.store(0, std::memory_order_relaxed);
    std::atomic<int> next_row{0}, coherent_pixels{0};

    const int workers = std::max(1, cv::getNumThreads());
    cv::parallel_for_(cv::Range(0, workers), [&](const cv::Range&) {
        std::vector<float> feature(source.layout.dims());
        ApproximateSearch approximate(source);
        int coherent = 0;
        for (int y = next_row.fetch_add(1); y < h; y = next_row.fetch_add(1)) {
            float* filtered_row = target.filtered.ptr<float>(y);
            int* map_row = source_map.ptr<int>(y);
            for (int x = 0; x < w; ++x) {
                if (y > 0) {
                    const int needed = std::min(x + 3, w);
                    while (done[y - 1].load(std::memory_order_acquire) < needed) std::this_thread::yield();
                }
                source.layout.gather(target, x, y, feature.data());
                const BestMatchResult best =
                    bestMatch(source, approximate, feature.data(), source_map, x, y, coherence_factor);
                coherent += best.coherent;
                map_row[x] = best.match.source;
                filtered_row[x] = a_filtered[best.match.source];
                done[y].store(x + 1, std::memory_order_release);
            }
        }
        coherent_pixels += coherent;
    }, workers);
    stats.coherent_pixels = coherent_pixels.load();
    stats.size = {w, h};
    stats.pixels = w * h;
    stats.synthesis_ms = msSince(start);
}

cv::Mat sourceMapToXY(const cv::Mat& source_map, int source_width) {
    cv::Mat xy(source_map.size(), CV_32SC2);
    for (int y = 0; y < xy.rows; ++y)
        for (int x = 0; x < xy.cols; ++x) {
            const int s = source_map.at<int>(y, x);
            xy.at<cv::Vec2i>(y, x) = {s % source_width, s / source_width};
        }
    return xy;
}

cv::Mat composeOutput(const StyleModel& model, const cv::Mat& source_map, const cv::Mat& b_bgr,
                      const cv::Mat& b_filtered_y, ColorMode mode) {
    if (mode == ColorMode::Luminance) {
        cv::Mat yiq = bgrToYiq(b_bgr);
        cv::insertChannel(b_filtered_y, yiq, 0);
        return yiqToBgr(yiq);
    }
    const cv::Mat& colour = model.filteredColour();
    cv::Mat out(source_map.size(), CV_8UC3);
    for (int y = 0; y < out.rows; ++y)
        for (int x = 0; x < out.cols; ++x) {
            const int s = source_map.at<int>(y, x);
            out.at<cv::Vec3b>(y, x) = colour.at<cv::Vec3b>(s / colour.cols, s % colour.cols);
        }
    return out;
}

}  // namespace

double AnalogyStats::coherentShare() const {
    long pixels = 0, coherent = 0;
    for (const LevelStats& l : levels) {
        pixels += l.pixels;
        coherent += l.coherent_pixels;
    }
    return pixels > 0 ? static_cast<double>(coherent) / pixels : 0.0;
}

cv::Mat targetLuminance(const cv::Mat& b_bgr) {
    cv::Mat y;
    cv::extractChannel(bgrToYiq(b_bgr), y, 0);
    return y;
}

AnalogyResult synthesizeImage(const cv::Mat& a, const cv::Mat& a_prime, const cv::Mat& b,
                              const AnalogyParams& params) {
    const StyleModel model(a, a_prime, b.size(), measureLuma(targetLuminance(b)), params);
    return synthesizeImage(model, b, params);
}

AnalogyResult synthesizeImage(const StyleModel& model, const cv::Mat& b, const AnalogyParams& params) {
    CV_Assert(b.type() == CV_8UC3);
    const auto start = Clock::now();
    const int levels = model.levels();
    const Pyramid b_pyr = gaussianPyramid(targetLuminance(b), levels);
    AnalogyResult result;
    result.stats.build_ms = model.buildMs();
    result.stats.levels.resize(levels);
    cv::Mat filtered, source_map;
    for (int i = 0; i < levels; ++i) {
        LevelPlanes target{b_pyr[i], b_pyr[i].clone(), {}, {}};
        if (i > 0) {
            target.coarse_unfiltered = b_pyr[i - 1];
            target.coarse_filtered = filtered;
        }
        synthesizeLevel(model.level(i), target, source_map,
                        coherenceFactor(params.kappa, i + 1, levels), result.stats.levels[i]);
        filtered = target.filtered;
    }
    result.output = composeOutput(model, source_map, b, filtered, params.color);
    result.source_map = sourceMapToXY(source_map, model.finest().width());
    result.stats.synthesis_ms = msSince(start);
    return result;
}

}  // namespace analogies

#include "engine/level_synthesis.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <thread>
#include <vector>

#include "engine/best_match.hpp"
#include "engine/timing.hpp"
#include "engine/workers.hpp"

namespace analogies {
namespace {

struct Decision {
    int source;
    PixelMode mode;
    bool coherent;
};

}  // namespace

CoherenceDegree::CoherenceDegree(const PreviousLevel& previous, const LevelPlanes& target)
    : prev_(previous), target_(target), w_(target.unfiltered.cols), h_(target.unfiltered.rows),
      stable_(target.unfiltered.size(), CV_8U) {
    const float tau = previous.thresholds.tau;
    const float* prev_b = previous.unfiltered.ptr<float>();
    for (int y = 0; y < h_; ++y) {
        const int* prev_row = previous.motion.prev.ptr<int>(y);
        const float* b_row = target.unfiltered.ptr<float>(y);
        uchar* stable_row = stable_.ptr<uchar>(y);
        for (int x = 0; x < w_; ++x)
            stable_row[x] = prev_row[x] >= 0 && std::abs(b_row[x] - prev_b[prev_row[x]]) <= tau;
    }
}

float CoherenceDegree::operator()(int x, int y) const {
    if (prev_.motion.prev.ptr<int>(y)[x] < 0) return 0.0f;
    const cv::Vec2s d = prev_.motion.displacement.ptr<cv::Vec2s>(y)[x];
    const int r = prev_.thresholds.n / 2;
    const float tau = prev_.thresholds.tau;
    const int slack = prev_.thresholds.slack_px;
    const float* prev_filtered = prev_.filtered.ptr<float>();
    const int x0 = std::max(0, x - r), x1 = std::min(w_ - 1, x + r);
    const int y0 = std::max(0, y - r), y1 = std::min(h_ - 1, y + r);
    int unchanged = 0;
    for (int ry = y0; ry <= y1; ++ry) {
        const uchar* stable = stable_.ptr<uchar>(ry);
        const cv::Vec2s* displacement = prev_.motion.displacement.ptr<cv::Vec2s>(ry);
        const int* prev = prev_.motion.prev.ptr<int>(ry);
        const float* filtered = target_.filtered.ptr<float>(ry);
        const int synthesised_end = ry < y ? x1 + 1 : ry == y ? x : x0;  // r before p in scan order
        for (int rx = x0; rx <= x1; ++rx) {
            if (!stable[rx] || std::abs(displacement[rx][0] - d[0]) > slack ||
                std::abs(displacement[rx][1] - d[1]) > slack)
                continue;
            if (rx < synthesised_end && std::abs(filtered[rx] - prev_filtered[prev[rx]]) > tau) continue;
            ++unchanged;
        }
    }
    return static_cast<float>(unchanged) / ((x1 - x0 + 1) * (y1 - y0 + 1));
}

int shortcutSubtreeSize(int points, float coh) {
    const double leaf = AnnIndex::kLeafSize;
    const double c = std::clamp(static_cast<double>(coh), 0.0, 1.0);
    const double size = std::pow(static_cast<double>(points), 1.0 - c) * std::pow(leaf, c);
    return std::max(2 * AnnIndex::kLeafSize, static_cast<int>(size));
}

// Pixels run in scan-line order as a wavefront over the worker threads: pixel (x, y) reads only
// rows above it up to column x + reach (the causal 5x5 and its coherence candidates: 2; coh's
// window: n / 2) and the previous frame, so row y may proceed once row y - 1 is reach + 1 pixels
// ahead (and so, in turn, every row above it). Every pixel
// sees exactly what the plain scan would have given it, whatever the number of threads. Workers
// claim rows in order, so the row a worker waits on is held by a running worker.
//
// target.filtered starts as a copy of B_l: a clamped causal read that falls on a pixel not yet
// synthesised (top rows) sees B_l's value there.
void synthesizeLevel(const SourceLevel& source, LevelPlanes& target, cv::Mat& source_map, cv::Mat& modes,
                     float coherence_factor, const cv::Mat& kappa_share, const PreviousLevel* previous,
                     LevelStats& stats, const cv::Mat* coarser_source_map) {
    const auto start = Clock::now();
    const int w = target.unfiltered.cols, h = target.unfiltered.rows;
    source_map.create(h, w, CV_32S);
    source_map.setTo(-1);
    modes.create(h, w, CV_8U);
    const float* a_filtered = source.planes.filtered.ptr<float>();
    CV_Assert(kappa_share.empty() || (kappa_share.size() == target.unfiltered.size() && kappa_share.type() == CV_32F));
    std::optional<CoherenceDegree> coherence;
    if (previous) coherence.emplace(*previous, target);

    const int reach = std::max(2, previous ? previous->thresholds.n / 2 : 0);
    std::vector<std::atomic<int>> done(h);  // pixels finished in each row
    for (auto& d : done) d.store(0, std::memory_order_relaxed);
    std::atomic<int> next_row{0};
    const int workers = currentWorkers().count();
    std::vector<LevelStats> partial(workers);

    parallelFor(workers, [&](int worker) {
        LevelStats& mine = partial[worker];
        std::vector<float> feature(source.layout.dims());
        ApproximateSearch approximate(source);

        auto factorAt = [&](int x, int y) {
            return kappa_share.empty() ? coherence_factor
                                       : 1.0f + (coherence_factor - 1.0f) * kappa_share.ptr<float>(y)[x];
        };
        auto coarserAt = [&](int x, int y) {
            return coarser_source_map ? upsampledMatch(source, coarser_source_map->ptr<int>(y / 2)[x / 2], x, y) : -1;
        };
        auto decide = [&](int x, int y) -> Decision {
            if (!previous) {
                source.layout.gather(target, x, y, feature.data());
                const BestMatchResult best =
                    bestMatch(source, approximate, feature.data(), source_map, x, y, factorAt(x, y), {});
                return {best.match.source, PixelMode::FirstFrame, best.coherent};
            }
            const CoherenceThresholds& t = previous->thresholds;
            const int prev_p = previous->motion.prev.at<int>(y, x);
            const float coh = (*coherence)(x, y);
            const int previous_match = prev_p >= 0 ? previous->source_map.ptr<int>()[prev_p] : -1;
            if (prev_p >= 0 && coh >= t.eps2) return {previous_match, PixelMode::Copy, false};
            source.layout.gather(target, x, y, feature.data());
            SearchScope scope;
            scope.coarser = coarserAt(x, y);
            if (t.temporal_candidate) scope.temporal = previous_match;
            const bool shortcut = prev_p >= 0 && coh >= t.eps1;
            if (shortcut) {
                scope.around = previous_match;
                scope.subtree_size = shortcutSubtreeSize(source.index->size(), coh);
            }
            const BestMatchResult best =
                bestMatch(source, approximate, feature.data(), source_map, x, y, factorAt(x, y), scope);
            return {best.match.source, shortcut ? PixelMode::Shortcut : PixelMode::Full, best.coherent};
        };

        for (int y = next_row.fetch_add(1); y < h; y = next_row.fetch_add(1)) {
            float* filtered_row = target.filtered.ptr<float>(y);
            int* map_row = source_map.ptr<int>(y);
            uchar* mode_row = modes.ptr<uchar>(y);
            for (int x = 0; x < w; ++x) {
                if (y > 0) {
                    const int needed = std::min(x + reach + 1, w);
                    while (done[y - 1].load(std::memory_order_acquire) < needed) std::this_thread::yield();
                }
                const Decision d = decide(x, y);
                map_row[x] = d.source;
                filtered_row[x] = a_filtered[d.source];
                mode_row[x] = static_cast<uchar>(d.mode);
                ++mine.mode_pixels[static_cast<int>(d.mode)];
                mine.coherent_pixels += d.coherent;
                done[y].store(x + 1, std::memory_order_release);
            }
        }
    });

    stats.size = {w, h};
    stats.pixels = w * h;
    stats.coherent_pixels = 0;
    stats.mode_pixels = {};
    for (const LevelStats& p : partial) {
        stats.coherent_pixels += p.coherent_pixels;
        for (int m = 0; m < kPixelModes; ++m) stats.mode_pixels[m] += p.mode_pixels[m];
    }
    stats.synthesis_ms = msSince(start);
}

}  // namespace analogies

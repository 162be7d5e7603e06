#include "engine/level_synthesis.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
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

constexpr int kPublishEvery = 8;  // pixels

struct alignas(64) RowProgress {
    std::atomic<int> done{0};  // pixels finished in the row
};

// Waits until `row` has finished `needed` pixels; `seen` keeps what was last read of it. A wait
// of a few pixels is spun; a long one (the row's worker is off its core, which decoding and
// encoding share) sleeps, so that the core goes to them instead of to sched_yield's round trips.
void waitFor(const RowProgress& row, int needed, int& seen) {
    for (int tries = 0; seen < needed; ++tries) {
        seen = row.done.load(std::memory_order_acquire);
        if (seen >= needed || tries < 64) continue;
        if (tries < 128)
            std::this_thread::yield();
        else
            std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
}

// r counts in coh(p) by its input (before its B' is read): r has a correspondence, its input
// luminance is unchanged (stable), and it moved as p did within the slack. In & rather than &&
// so that the count over every pixel runs in vectors.
inline bool keptAlike(uchar r_stable, int ddx, int ddy, int slack) {
    return r_stable & (ddx <= slack) & (ddx >= -slack) & (ddy <= slack) & (ddy >= -slack);
}

}  // namespace

CoherenceDegree::CoherenceDegree(const PreviousLevel& previous, const LevelPlanes& target)
    : prev_(previous),
      target_(target),
      w_(target.unfiltered.cols),
      h_(target.unfiltered.rows),
      radius_(previous.thresholds.n / 2),
      stable_(target.unfiltered.size(), CV_8U),
      kept_(target.unfiltered.size(), CV_8U),
      changed_before_(h_, w_ + 1, CV_32S, cv::Scalar(0)) {
    const float tau = previous.thresholds.tau;
    const float* prev_b = previous.unfiltered.ptr<float>();
    parallelForRanges(h_, [&](int begin, int end) {
        for (int y = begin; y < end; ++y) {
            const int* prev_row = previous.motion.prev.ptr<int>(y);
            const float* b_row = target.unfiltered.ptr<float>(y);
            uchar* stable_row = stable_.ptr<uchar>(y);
            for (int x = 0; x < w_; ++x)
                stable_row[x] = prev_row[x] >= 0 && std::abs(b_row[x] - prev_b[prev_row[x]]) <= tau;
        }
    });
    // Window offset by window offset, so that the inner loop runs along a row (in vectors).
    parallelForRanges(h_, [&](int begin, int end) {
        const int slack = previous.thresholds.slack_px, radius = radius_, w = w_, h = h_;
        for (int y = begin; y < end; ++y) {
            const short* d = previous.motion.displacement.ptr<short>(y);  // (dx, dy) pairs
            uchar* kept_row = kept_.ptr<uchar>(y);
            std::fill(kept_row, kept_row + w, uchar{0});
            for (int ry = std::max(0, y - radius); ry <= std::min(h - 1, y + radius); ++ry) {
                const uchar* stable = stable_.ptr<uchar>(ry);
                const short* rd = previous.motion.displacement.ptr<short>(ry);
                for (int dx = -radius; dx <= radius; ++dx) {
                    const int x0 = std::max(0, -dx), x1 = std::min(w, w - dx);
                    for (int x = x0; x < x1; ++x) {
                        const int ddx = rd[2 * (x + dx)] - d[2 * x], ddy = rd[2 * (x + dx) + 1] - d[2 * x + 1];
                        kept_row[x] += keptAlike(stable[x + dx], ddx, ddy, slack);
                    }
                }
            }
        }
    });
}

bool CoherenceDegree::keptRelativeTo(int rx, int ry, cv::Vec2s d) const {
    const cv::Vec2s rd = prev_.motion.displacement.ptr<cv::Vec2s>(ry)[rx];
    return keptAlike(stable_.ptr<uchar>(ry)[rx], rd[0] - d[0], rd[1] - d[1], prev_.thresholds.slack_px);
}

void CoherenceDegree::synthesised(int x, int y) {
    const int prev_r = prev_.motion.prev.ptr<int>(y)[x];
    const bool changed = prev_r >= 0 && std::abs(target_.filtered.ptr<float>(y)[x] -
                                                 prev_.filtered.ptr<float>()[prev_r]) > prev_.thresholds.tau;
    int* row = changed_before_.ptr<int>(y);
    row[x + 1] = row[x] + changed;
}

float CoherenceDegree::operator()(int x, int y) const {
    if (prev_.motion.prev.ptr<int>(y)[x] < 0) return 0.0f;
    const int x0 = std::max(0, x - radius_), x1 = std::min(w_ - 1, x + radius_);
    const int y0 = std::max(0, y - radius_), y1 = std::min(h_ - 1, y + radius_);
    int unchanged = kept_.ptr<uchar>(y)[x];
    // The synthesised part of the window: whole rows above p, and the pixels left of p in its row.
    auto changedIn = [&](int ry, int end) {
        const int* row = changed_before_.ptr<int>(ry);
        return row[end] - row[x0];
    };
    int changed = changedIn(y, x);
    for (int ry = y0; ry < y; ++ry) changed += changedIn(ry, x1 + 1);
    if (changed > 0) {
        const cv::Vec2s d = prev_.motion.displacement.ptr<cv::Vec2s>(y)[x];
        for (int ry = y0; ry <= y; ++ry) {
            const int* row = changed_before_.ptr<int>(ry);
            for (int rx = x0; rx < (ry < y ? x1 + 1 : x); ++rx)
                if (row[rx + 1] != row[rx] && keptRelativeTo(rx, ry, d)) --unchanged;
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
// claim rows in order, so the row a worker waits on is held by a running worker. A row's progress
// is published every kPublishEvery pixels, each row's counter on its own cache line: published
// on every pixel, beside the row above's, the two workers' writes took the line from each other
// at every pixel of a frame that is mostly copies. Publishing less often only makes the row
// below wait longer, never read sooner.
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
    std::vector<RowProgress> progress(h);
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
            int above_done = 0;  // what was last read of row y - 1's progress
            for (int x = 0; x < w; ++x) {
                if (y > 0) waitFor(progress[y - 1], std::min(x + reach + 1, w), above_done);
                const Decision d = decide(x, y);
                map_row[x] = d.source;
                filtered_row[x] = a_filtered[d.source];
                mode_row[x] = static_cast<uchar>(d.mode);
                if (coherence) coherence->synthesised(x, y);
                ++mine.mode_pixels[static_cast<int>(d.mode)];
                mine.coherent_pixels += d.coherent;
                if ((x + 1) % kPublishEvery == 0 || x + 1 == w)
                    progress[y].done.store(x + 1, std::memory_order_release);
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

#include "engine/motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "engine/pyramid.hpp"
#include "engine/simd.hpp"
#include "engine/workers.hpp"

namespace analogies {
namespace {

struct Displacement {
    int dx, dy;
};

// The window's displacements in tie-break order: smaller |d| first, then u's scan order.
std::vector<Displacement> windowOrder(int radius) {
    std::vector<Displacement> order;
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) order.push_back({dx, dy});
    std::stable_sort(order.begin(), order.end(), [](const Displacement& a, const Displacement& b) {
        return a.dx * a.dx + a.dy * a.dy < b.dx * b.dx + b.dy * b.dy;
    });
    return order;
}

// For one displacement d, the N x N sum of absolute differences at every p of an area whose
// u = p + d lies inside the frame, kept where it beats the best so far. Per row two
// fused passes in 16-bit lanes the compiler vectorises: the column sums over a ring of N
// difference rows take in the newest row and drop the oldest, then an N-tap horizontal sum is
// compared with the best (N <= 9 keeps 81 * 255 plus the penalty in range). Frames are padded
// by `pad`. N is a template parameter so that the horizontal taps unroll.
template <int N>
class SadPass {
public:
    SadPass(const cv::Mat& current_padded, const cv::Mat& previous_padded, cv::Size size, int pad)
        : cur_(current_padded),
          prev_(previous_padded),
          size_(size),
          pad_(pad),
          columns_(size.width + N - 1),
          ring_(N, std::vector<uint16_t>(size.width + N - 1)) {}

    ANALOGIES_AVX2_CLONE
    void run(const Displacement& d, int16_t index, const cv::Rect& area, uint16_t penalty, cv::Mat& best_cost,
             cv::Mat& best_index) {
        constexpr int r = N / 2;
        const int x0 = std::max(area.x, -d.dx), x1 = std::min(area.x + area.width, size_.width - d.dx);
        const int y0 = std::max(area.y, -d.dy), y1 = std::min(area.y + area.height, size_.height - d.dy);
        if (x0 >= x1 || y0 >= y1) return;
        const int count = x1 - x0, span = count + N - 1;
        std::fill(columns_.begin(), columns_.begin() + span, 0);
        for (auto& row : ring_) std::fill(row.begin(), row.begin() + span, 0);
        for (int k = 0; k < N - 1; ++k) replaceRow(y0 - r + k, d, x0, span, k);
        for (int y = y0; y < y1; ++y) {
            // The slot of row y - r - 1, the oldest, is where row y + r goes.
            replaceRow(y + r, d, x0, span, (y - y0 + N - 1) % N);
            const uint16_t* __restrict columns = columns_.data();
            uint16_t* __restrict cost = best_cost.ptr<uint16_t>(y) + x0;
            int16_t* __restrict chosen = best_index.ptr<int16_t>(y) + x0;
            for (int i = 0; i < count; ++i) {
                uint16_t sad = penalty;
                for (int k = 0; k < N; ++k) sad = static_cast<uint16_t>(sad + columns[i + k]);
                const bool better = sad < cost[i];
                cost[i] = better ? sad : cost[i];
                chosen[i] = better ? index : chosen[i];
            }
        }
    }

private:
    // |current(y) - previous(y + dy)| from column x0 - N/2 on replaces ring slot `slot` in the
    // column sums (a slot not yet filled holds zeros).
    void replaceRow(int y, const Displacement& d, int x0, int span, int slot) {
        const uint8_t* __restrict c = cur_.ptr<uint8_t>(y + pad_) + pad_ + x0 - N / 2;
        const uint8_t* __restrict p = prev_.ptr<uint8_t>(y + d.dy + pad_) + pad_ + x0 + d.dx - N / 2;
        uint16_t* __restrict row = ring_[slot].data();
        uint16_t* __restrict sums = columns_.data();
        for (int i = 0; i < span; ++i) {
            const uint16_t diff = static_cast<uint16_t>(c[i] > p[i] ? c[i] - p[i] : p[i] - c[i]);
            sums[i] = static_cast<uint16_t>(sums[i] + diff - row[i]);
            row[i] = diff;
        }
    }

    const cv::Mat& cur_;
    const cv::Mat& prev_;
    cv::Size size_;
    int pad_;
    std::vector<uint16_t> columns_;
    std::vector<std::vector<uint16_t>> ring_;
};

// A part of the frame and the displacements it tries: indices into the window's tie-break order,
// ascending, so that the first of equal costs is the one the tie rule prefers.
struct SearchArea {
    cv::Rect area;
    std::vector<int16_t> candidates;
};

template <int N>
void searchAreas(const cv::Mat& cur_padded, const cv::Mat& prev_padded, cv::Size size, int pad,
                 const std::vector<Displacement>& order, const std::vector<uint16_t>& penalties,
                 const std::vector<SearchArea>& areas, int first, int last, cv::Mat& best_cost, cv::Mat& best_index) {
    SadPass<N> pass(cur_padded, prev_padded, size, pad);
    for (int a = first; a < last; ++a)
        for (int16_t k : areas[a].candidates) pass.run(order[k], k, areas[a].area, penalties[k], best_cost, best_index);
}

// The full search: row stripes that try every displacement. A fixed count of stripes keeps the
// split, and so the output, independent of the thread count.
std::vector<SearchArea> windowStripes(cv::Size size, int window_size) {
    constexpr int stripes = 8;
    std::vector<int16_t> every(window_size);
    for (int k = 0; k < window_size; ++k) every[k] = static_cast<int16_t>(k);
    std::vector<SearchArea> areas;
    for (int s = 0; s < stripes; ++s) {
        const int y0 = size.height * s / stripes, y1 = size.height * (s + 1) / stripes;
        areas.push_back({cv::Rect(0, y0, size.width, y1 - y0), every});
    }
    return areas;
}

// Tiles of the coarse-to-fine search: each tries the union of its pixels' candidates, in whole
// passes over the tile (which keeps the passes vectorised). Smaller tiles try fewer displacements
// for more overhead per pass: 16 and 64 were no faster, and 64 raised the endpoint error.
constexpr int kTile_px = 32;
// Around zero every tile also tries this far, so that still detail beside a moving coarse
// neighbourhood keeps its zero motion.
constexpr int kZeroReach_px = 1;

// The displacements a tile tries: those the coarser level chose over the tile's footprint and one
// coarse pixel around it, doubled, each +-1 in x and y; and those within kZeroReach_px of zero.
// index_of maps (dy + radius) * (2 radius + 1) + dx + radius to the tie-break order.
std::vector<int16_t> tileCandidates(const cv::Mat& coarser, const cv::Rect& tile, int radius,
                                    const std::vector<int16_t>& index_of) {
    const int side = 2 * radius + 1;
    std::vector<char> tried(index_of.size(), 0);
    auto markAround = [&](int cx, int cy, int reach) {
        for (int dy = std::max(-radius, cy - reach); dy <= std::min(radius, cy + reach); ++dy)
            for (int dx = std::max(-radius, cx - reach); dx <= std::min(radius, cx + reach); ++dx)
                tried[index_of[(dy + radius) * side + dx + radius]] = 1;
    };
    markAround(0, 0, kZeroReach_px);
    const int x0 = std::max(0, tile.x / 2 - 1), x1 = std::min(coarser.cols - 1, (tile.x + tile.width - 1) / 2 + 1);
    const int y0 = std::max(0, tile.y / 2 - 1), y1 = std::min(coarser.rows - 1, (tile.y + tile.height - 1) / 2 + 1);
    for (int y = y0; y <= y1; ++y) {
        const cv::Vec2s* d = coarser.ptr<cv::Vec2s>(y);
        for (int x = x0; x <= x1; ++x)
            if (x == x0 || d[x] != d[x - 1]) markAround(2 * d[x][0], 2 * d[x][1], 1);  // runs are common
    }
    std::vector<int16_t> candidates;
    for (size_t k = 0; k < tried.size(); ++k)
        if (tried[k]) candidates.push_back(static_cast<int16_t>(k));
    return candidates;
}

// The coarse-to-fine search: tiles that try what the coarser level's field suggests.
std::vector<SearchArea> coarseToFineTiles(cv::Size size, const cv::Mat& coarser, int radius,
                                          const std::vector<Displacement>& order) {
    CV_Assert(coarser.type() == CV_16SC2 && coarser.cols == (size.width + 1) / 2 &&
              coarser.rows == (size.height + 1) / 2);
    const int side = 2 * radius + 1;
    std::vector<int16_t> index_of(order.size());
    for (size_t k = 0; k < order.size(); ++k)
        index_of[(order[k].dy + radius) * side + order[k].dx + radius] = static_cast<int16_t>(k);
    std::vector<SearchArea> areas;
    for (int y = 0; y < size.height; y += kTile_px)
        for (int x = 0; x < size.width; x += kTile_px) {
            const cv::Rect tile(x, y, std::min(kTile_px, size.width - x), std::min(kTile_px, size.height - y));
            areas.push_back({tile, tileCandidates(coarser, tile, radius, index_of)});
        }
    return areas;
}

// What one estimate works in, kept between estimates of one size.
struct MotionBuffers {
    cv::Mat cur_padded, prev_padded, best_cost, best_index;
    int radius = -1;
    float smoothness = -1.0f;
    std::vector<Displacement> order;  // windowOrder(radius)
    std::vector<uint16_t> penalties;  // the smoothness term of each displacement of `order`
    std::vector<uint16_t> nearest;    // oneToOne's
};

// The one-to-one rule over `displacement`, into `prev`.
void oneToOneInto(const cv::Mat& displacement, std::vector<uint16_t>& nearest, cv::Mat& prev) {
    CV_Assert(displacement.type() == CV_16SC2);
    const int w = displacement.cols, h = displacement.rows;
    // For each u, the smallest |d|^2 of the pixels that chose it; then, in scan order, the first
    // claimant with that |d|^2 takes u (and marks it taken: no |d|^2 reaches kTaken).
    constexpr uint16_t kTaken = std::numeric_limits<uint16_t>::max();
    nearest.assign(static_cast<size_t>(w) * h, kTaken);
    auto squared = [](const cv::Vec2s& d) { return static_cast<uint16_t>(d[0] * d[0] + d[1] * d[1]); };
    for (int y = 0; y < h; ++y) {
        const cv::Vec2s* d = displacement.ptr<cv::Vec2s>(y);
        for (int x = 0; x < w; ++x) {
            uint16_t& n = nearest[(y + d[x][1]) * w + x + d[x][0]];
            n = std::min(n, squared(d[x]));
        }
    }
    prev.create(h, w, CV_32S);
    for (int y = 0; y < h; ++y) {
        const cv::Vec2s* d = displacement.ptr<cv::Vec2s>(y);
        int* out = prev.ptr<int>(y);
        for (int x = 0; x < w; ++x) {
            const int u = (y + d[x][1]) * w + x + d[x][0];
            const bool claims = nearest[u] == squared(d[x]);
            out[x] = claims ? u : -1;
            if (claims) nearest[u] = kTaken;
        }
    }
}

void estimateInto(const cv::Mat& current, const cv::Mat& previous, int n, float smoothness, const cv::Mat& coarser,
                  MotionBuffers& b, MotionField& field) {
    CV_Assert(current.type() == CV_8U && previous.type() == CV_8U && current.size() == previous.size());
    CV_Assert(n % 2 == 1 && n >= 1 && n <= 9);
    const int radius = 3 * n, pad = radius + n / 2;
    cv::copyMakeBorder(current, b.cur_padded, pad, pad, pad, pad, cv::BORDER_REPLICATE);
    cv::copyMakeBorder(previous, b.prev_padded, pad, pad, pad, pad, cv::BORDER_REPLICATE);
    if (b.radius != radius || b.smoothness != smoothness) {
        b.order = windowOrder(radius);
        // The smoothness term in sum-of-differences units (the sums run over n * n pixels).
        b.penalties.clear();
        for (const Displacement& d : b.order)
            b.penalties.push_back(
                static_cast<uint16_t>(std::lround(smoothness * n * n * (std::abs(d.dx) + std::abs(d.dy)))));
        b.radius = radius;
        b.smoothness = smoothness;
    }
    b.best_cost.create(current.size(), CV_16U);
    b.best_cost.setTo(std::numeric_limits<uint16_t>::max());
    b.best_index.create(current.size(), CV_16S);
    b.best_index.setTo(0);
    const auto search = n == 1   ? searchAreas<1>
                        : n == 3 ? searchAreas<3>
                        : n == 5 ? searchAreas<5>
                        : n == 7 ? searchAreas<7>
                                 : searchAreas<9>;
    // Each area writes only its own pixels: the areas are independent.
    const std::vector<SearchArea> areas = coarser.empty()
                                              ? windowStripes(current.size(), static_cast<int>(b.order.size()))
                                              : coarseToFineTiles(current.size(), coarser, radius, b.order);
    parallelForRanges(static_cast<int>(areas.size()), [&](int begin, int end) {
        search(b.cur_padded, b.prev_padded, current.size(), pad, b.order, b.penalties, areas, begin, end,
               b.best_cost, b.best_index);
    });

    field.displacement.create(current.size(), CV_16SC2);
    for (int y = 0; y < current.rows; ++y) {
        const int16_t* index = b.best_index.ptr<int16_t>(y);
        cv::Vec2s* out = field.displacement.ptr<cv::Vec2s>(y);
        for (int x = 0; x < current.cols; ++x) {
            const Displacement& d = b.order[index[x]];
            out[x] = {static_cast<short>(d.dx), static_cast<short>(d.dy)};
        }
    }
    oneToOneInto(field.displacement, b.nearest, field.prev);
}

}  // namespace

cv::Mat oneToOne(const cv::Mat& displacement) {
    std::vector<uint16_t> nearest;
    cv::Mat prev;
    oneToOneInto(displacement, nearest, prev);
    return prev;
}

MotionField estimateMotion(const cv::Mat& current, const cv::Mat& previous, int n, float smoothness,
                           const cv::Mat& coarser) {
    MotionBuffers buffers;
    MotionField field;
    estimateInto(current, previous, n, smoothness, coarser, buffers, field);
    return field;
}

struct MotionEstimator::Buffers : MotionBuffers {};

MotionEstimator::MotionEstimator(int n, float smoothness, MotionSearch search)
    : n_(n), smoothness_(smoothness), search_(search), buffers_(std::make_unique<Buffers>()) {}
MotionEstimator::~MotionEstimator() = default;
MotionEstimator::MotionEstimator(MotionEstimator&&) noexcept = default;
MotionEstimator& MotionEstimator::operator=(MotionEstimator&&) noexcept = default;

const MotionField& MotionEstimator::estimate(int level, const cv::Mat& current, const cv::Mat& previous) {
    CV_Assert(level >= 0);
    if (static_cast<int>(fields_.size()) <= level) fields_.resize(level + 1);
    const bool from_coarser = search_ == MotionSearch::CoarseToFine && level > 0;
    estimateInto(current, previous, n_, smoothness_, from_coarser ? fields_[level - 1].displacement : cv::Mat(),
                 *buffers_, fields_[level]);
    return fields_[level];
}

const MotionField& MotionEstimator::estimatePyramid(const cv::Mat& current, const cv::Mat& previous, int levels) {
    CV_Assert((current.type() == CV_8U || current.type() == CV_32F) && previous.type() == current.type());
    cv::Mat current_f, previous_f;
    current.convertTo(current_f, CV_32F);
    previous.convertTo(previous_f, CV_32F);
    const Pyramid current_pyr = gaussianPyramid(current_f, levels), previous_pyr = gaussianPyramid(previous_f, levels);
    // The full search needs no coarser level: only the finest is estimated.
    for (int i = search_ == MotionSearch::Full ? levels - 1 : 0; i < levels; ++i) {
        cv::Mat cur_u8, prev_u8;
        current_pyr[i].convertTo(cur_u8, CV_8U);
        previous_pyr[i].convertTo(prev_u8, CV_8U);
        estimate(i, cur_u8, prev_u8);
    }
    return fields_[levels - 1];
}

}  // namespace analogies

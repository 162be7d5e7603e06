#include "engine/motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "engine/simd.hpp"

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

// For one displacement d, the N x N sum of absolute differences at every p of rows [y_begin,
// y_end) whose u = p + d lies inside the frame, kept where it beats the best so far. Per row two
// fused passes in 16-bit lanes the compiler vectorises: the column sums over a ring of N
// difference rows take in the newest row and drop the oldest, then an N-tap horizontal sum is
// compared with the best (N <= 9 keeps 81 * 255 plus the penalty in range). Frames are padded
// by `pad`. N is a template parameter so that the horizontal taps unroll.
template <int N>
class SadPass {
public:
    SadPass(const cv::Mat& current_padded, const cv::Mat& previous_padded, cv::Size size, int pad)
        : cur_(current_padded), prev_(previous_padded), size_(size), pad_(pad), columns_(size.width + N - 1),
          ring_(N, std::vector<uint16_t>(size.width + N - 1)) {}

    ANALOGIES_AVX2_CLONE
    void run(const Displacement& d, int16_t index, int y_begin, int y_end, uint16_t penalty, cv::Mat& best_cost,
             cv::Mat& best_index) {
        constexpr int r = N / 2;
        const int x0 = std::max(0, -d.dx), x1 = std::min(size_.width, size_.width - d.dx);
        const int y0 = std::max(y_begin, -d.dy), y1 = std::min(y_end, size_.height - d.dy);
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

// Every displacement of the window over rows [y_begin, y_end), in tie-break order.
template <int N>
void searchWindow(const cv::Mat& cur_padded, const cv::Mat& prev_padded, cv::Size size, int pad,
                  const std::vector<Displacement>& order, const std::vector<uint16_t>& penalties, int y_begin,
                  int y_end, cv::Mat& best_cost, cv::Mat& best_index) {
    SadPass<N> pass(cur_padded, prev_padded, size, pad);
    for (size_t k = 0; k < order.size(); ++k)
        pass.run(order[k], static_cast<int16_t>(k), y_begin, y_end, penalties[k], best_cost, best_index);
}

}  // namespace

cv::Mat oneToOne(const cv::Mat& displacement) {
    CV_Assert(displacement.type() == CV_16SC2);
    const int w = displacement.cols, h = displacement.rows;
    // For each u, the smallest |d|^2 of the pixels that chose it; then, in scan order, the first
    // claimant with that |d|^2 takes u (and marks it taken: no |d|^2 reaches kTaken).
    constexpr uint16_t kTaken = std::numeric_limits<uint16_t>::max();
    std::vector<uint16_t> nearest(static_cast<size_t>(w) * h, kTaken);
    auto squared = [](const cv::Vec2s& d) { return static_cast<uint16_t>(d[0] * d[0] + d[1] * d[1]); };
    for (int y = 0; y < h; ++y) {
        const cv::Vec2s* d = displacement.ptr<cv::Vec2s>(y);
        for (int x = 0; x < w; ++x) {
            uint16_t& n = nearest[(y + d[x][1]) * w + x + d[x][0]];
            n = std::min(n, squared(d[x]));
        }
    }
    cv::Mat prev(h, w, CV_32S);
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
    return prev;
}

MotionField estimateMotion(const cv::Mat& current, const cv::Mat& previous, int n, float smoothness) {
    CV_Assert(current.type() == CV_8U && previous.type() == CV_8U && current.size() == previous.size());
    CV_Assert(n % 2 == 1 && n >= 1 && n <= 9);
    const int radius = 3 * n, pad = radius + n / 2;
    cv::Mat cur_padded, prev_padded;
    cv::copyMakeBorder(current, cur_padded, pad, pad, pad, pad, cv::BORDER_REPLICATE);
    cv::copyMakeBorder(previous, prev_padded, pad, pad, pad, pad, cv::BORDER_REPLICATE);

    const std::vector<Displacement> order = windowOrder(radius);
    // The smoothness term in sum-of-differences units (the sums run over n * n pixels).
    std::vector<uint16_t> penalties;
    for (const Displacement& d : order)
        penalties.push_back(static_cast<uint16_t>(std::lround(smoothness * n * n * (std::abs(d.dx) + std::abs(d.dy)))));
    cv::Mat best_cost(current.size(), CV_16U, cv::Scalar(std::numeric_limits<uint16_t>::max()));
    cv::Mat best_index(current.size(), CV_16S, cv::Scalar(0));
    const auto search = n == 1 ? searchWindow<1> : n == 3 ? searchWindow<3> : n == 5 ? searchWindow<5>
                      : n == 7 ? searchWindow<7> : searchWindow<9>;
    // Row stripes are independent, and a fixed count keeps the split independent of threads.
    const int stripes = 8;
    cv::parallel_for_(cv::Range(0, stripes), [&](const cv::Range& range) {
        for (int s = range.start; s < range.end; ++s)
            search(cur_padded, prev_padded, current.size(), pad, order, penalties, current.rows * s / stripes,
                   current.rows * (s + 1) / stripes, best_cost, best_index);
    });

    MotionField field;
    field.displacement.create(current.size(), CV_16SC2);
    for (int y = 0; y < current.rows; ++y) {
        const int16_t* index = best_index.ptr<int16_t>(y);
        cv::Vec2s* out = field.displacement.ptr<cv::Vec2s>(y);
        for (int x = 0; x < current.cols; ++x) {
            const Displacement& d = order[index[x]];
            out[x] = {static_cast<short>(d.dx), static_cast<short>(d.dy)};
        }
    }
    field.prev = oneToOne(field.displacement);
    return field;
}

}  // namespace analogies

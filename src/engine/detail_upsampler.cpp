#include "engine/detail_upsampler.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "engine/workers.hpp"

namespace analogies {

namespace {

// `plane` (CV_32FC(channels), at least 2x2) read bilinearly at (x, y), clamped to its border.
template <int channels>
void sampleBilinear(const cv::Mat& plane, float x, float y, float* out) {
    x = std::clamp(x, 0.0f, static_cast<float>(plane.cols - 1));
    y = std::clamp(y, 0.0f, static_cast<float>(plane.rows - 1));
    const int x0 = std::min(static_cast<int>(x), plane.cols - 2), y0 = std::min(static_cast<int>(y), plane.rows - 2);
    const float fx = x - x0, fy = y - y0;
    const float* r0 = plane.ptr<float>(y0) + x0 * channels;
    const float* r1 = plane.ptr<float>(y0 + 1) + x0 * channels;
    for (int c = 0; c < channels; ++c) {
        const float top = r0[c] + fx * (r0[channels + c] - r0[c]);
        const float bottom = r1[c] + fx * (r1[channels + c] - r1[c]);
        out[c] = top + fy * (bottom - top);
    }
}

// One axis of the output's pixels on the working grid: each output pixel's working position,
// its two nearest working pixels (clamped to the grid) and the second one's weight. The position
// is kept as it is, past the first pixel's centre too: only the neighbours are clamped (clamping
// it would smear the top and left borders).
struct AxisTap {
    float position;
    int near, far;
    float far_weight;
};

std::vector<AxisTap> axisTaps(int output, int working) {
    const float to_working = static_cast<float>(working) / output;
    std::vector<AxisTap> taps(output);
    for (int i = 0; i < output; ++i) {
        const float v = (i + 0.5f) * to_working - 0.5f;
        const int v0 = static_cast<int>(std::floor(v));
        taps[i] = {v, std::clamp(v0, 0, working - 1), std::clamp(v0 + 1, 0, working - 1), v - v0};
    }
    return taps;
}

struct DetailReading {
    const cv::Mat& base;       // B' upsampled bilinearly, at the output's size
    const cv::Mat& source_xy;  // s(q) at the working size
    std::vector<AxisTap> columns, rows;
    float to_full_x, to_full_y;  // working A' -> A' at the layer's size (pixel centres aligned)
};

// Output rows [begin, end): base plus gain times the detail layer (`channels` 3: A''s colours; 1:
// its luminance, added to each of B''s channels).
template <int channels>
void addDetailRows(const DetailReading& r, const cv::Mat& detail, float gain, int begin, int end, cv::Mat& out) {
    for (int y = begin; y < end; ++y) {
        const AxisTap& ty = r.rows[y];
        const cv::Vec2i* near_row = r.source_xy.ptr<cv::Vec2i>(ty.near);
        const cv::Vec2i* far_row = r.source_xy.ptr<cv::Vec2i>(ty.far);
        const cv::Vec3b* base_row = r.base.ptr<cv::Vec3b>(y);
        cv::Vec3b* out_row = out.ptr<cv::Vec3b>(y);
        for (int x = 0; x < out.cols; ++x) {
            const AxisTap& tx = r.columns[x];
            // The four working neighbours' offsets s(q) - q, and their bilinear weights.
            const cv::Vec2i offsets[4] = {
                near_row[tx.near] - cv::Vec2i(tx.near, ty.near), near_row[tx.far] - cv::Vec2i(tx.far, ty.near),
                far_row[tx.near] - cv::Vec2i(tx.near, ty.far), far_row[tx.far] - cv::Vec2i(tx.far, ty.far)};
            const float wx = tx.far_weight, wy = ty.far_weight;
            const float weights[4] = {(1 - wx) * (1 - wy), wx * (1 - wy), (1 - wx) * wy, wx * wy};
            float sum[channels] = {};
            // A coherent neighbour (s(q) - q that of the one read before it) reads the same place:
            // inside a patch of A' copied whole, as most pixels are, once for all four.
            cv::Vec2i read_offset(INT_MIN, INT_MIN);
            float value[channels] = {};
            for (int i = 0; i < 4; ++i) {
                if (weights[i] == 0.0f) continue;
                if (offsets[i] != read_offset) {
                    sampleBilinear<channels>(detail, (offsets[i][0] + tx.position + 0.5f) * r.to_full_x - 0.5f,
                                             (offsets[i][1] + ty.position + 0.5f) * r.to_full_y - 0.5f, value);
                    read_offset = offsets[i];
                }
                for (int c = 0; c < channels; ++c) sum[c] += weights[i] * value[c];
            }
            for (int c = 0; c < 3; ++c)
                out_row[x][c] = cv::saturate_cast<uchar>(base_row[x][c] + gain * sum[channels == 3 ? c : 0]);
        }
    }
}

}  // namespace

PaintingDetail::PaintingDetail(cv::Mat a_prime, cv::Size working) : a_prime_(std::move(a_prime)), working_(working) {
    CV_Assert(a_prime_.type() == CV_8UC3 && a_prime_.cols >= 2 && a_prime_.rows >= 2 && !working.empty());
}

std::shared_ptr<const PaintingDetail::Layer> PaintingDetail::layerFor(double scale) const {
    const cv::Size size(std::clamp(static_cast<int>(std::lround(working_.width * scale)), 2, a_prime_.cols),
                        std::clamp(static_cast<int>(std::lround(working_.height * scale)), 2, a_prime_.rows));
    {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const auto& layer : kept_)
            if (layer->bgr.size() == size) return layer;
    }
    // Made outside the lock: another thread asking for another scale does not wait for it.
    // Detail finer than the output's pixels would alias there: A' at the output's scale, not its own.
    cv::Mat full, at_size, working, back;
    a_prime_.convertTo(full, CV_32FC3);
    cv::resize(full, at_size, size, 0, 0, cv::INTER_AREA);
    cv::resize(full, working, working_, 0, 0, cv::INTER_AREA);
    cv::resize(working, back, size, 0, 0, cv::INTER_LINEAR);
    auto layer = std::make_shared<Layer>();
    layer->bgr = at_size - back;
    cv::cvtColor(layer->bgr, layer->y, cv::COLOR_BGR2GRAY);
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& kept : kept_)
        if (kept->bgr.size() == size) return kept;  // made meanwhile by another thread: one copy
    if (kept_.size() == kKeptLayers) kept_.erase(kept_.begin());
    kept_.push_back(layer);
    return layer;
}

cv::Mat upsampleWithDetail(const cv::Mat& b_prime, const cv::Mat& source_xy, const PaintingDetail& painting,
                           cv::Size output_size, float luminance_gain) {
    CV_Assert(b_prime.type() == CV_8UC3 && source_xy.type() == CV_32SC2 && source_xy.size() == b_prime.size());
    if (output_size == b_prime.size()) return b_prime;
    cv::Mat out;
    if (output_size.width <= b_prime.cols && output_size.height <= b_prime.rows) {
        cv::resize(b_prime, out, output_size, 0, 0, cv::INTER_AREA);
        return out;
    }
    cv::Mat base;
    cv::resize(b_prime, base, output_size, 0, 0, cv::INTER_LINEAR);
    out.create(output_size, CV_8UC3);
    const double scale = std::max(static_cast<double>(output_size.width) / b_prime.cols,
                                  static_cast<double>(output_size.height) / b_prime.rows);
    const std::shared_ptr<const PaintingDetail::Layer> layer = painting.layerFor(scale);
    const DetailReading reading{base,
                                source_xy,
                                axisTaps(output_size.width, b_prime.cols),
                                axisTaps(output_size.height, b_prime.rows),
                                static_cast<float>(layer->bgr.cols) / painting.working().width,
                                static_cast<float>(layer->bgr.rows) / painting.working().height};
    parallelForRanges(output_size.height, [&](int begin, int end) {
        if (luminance_gain <= 0.0f)
            addDetailRows<3>(reading, layer->bgr, 1.0f, begin, end, out);
        else
            addDetailRows<1>(reading, layer->y, luminance_gain, begin, end, out);
    });
    return out;
}

}  // namespace analogies

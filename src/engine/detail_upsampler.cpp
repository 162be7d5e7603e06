#include "engine/detail_upsampler.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <opencv2/imgproc.hpp>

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
    const bool colour = luminance_gain <= 0.0f;
    const double scale = std::max(static_cast<double>(output_size.width) / b_prime.cols,
                                  static_cast<double>(output_size.height) / b_prime.rows);
    const std::shared_ptr<const PaintingDetail::Layer> layer = painting.layerFor(scale);
    const cv::Mat& detail = colour ? layer->bgr : layer->y;
    // Output pixel -> working pixel, and working A' -> A' at its own size (pixel centres aligned).
    const float to_working_x = static_cast<float>(b_prime.cols) / output_size.width;
    const float to_working_y = static_cast<float>(b_prime.rows) / output_size.height;
    const float to_full_x = static_cast<float>(detail.cols) / painting.working().width;
    const float to_full_y = static_cast<float>(detail.rows) / painting.working().height;
    parallelForRanges(output_size.height, [&](int begin, int end) {
        for (int y = begin; y < end; ++y) {
            // The working position is read as it is, past the first pixel's centre too: only the
            // neighbours are clamped (clamping it would smear the top and left borders).
            const float v = (y + 0.5f) * to_working_y - 0.5f;
            const int v0 = static_cast<int>(std::floor(v));
            const int q_y0 = std::clamp(v0, 0, b_prime.rows - 1), q_y1 = std::clamp(v0 + 1, 0, b_prime.rows - 1);
            const float wy = v - v0;
            const cv::Vec3b* base_row = base.ptr<cv::Vec3b>(y);
            cv::Vec3b* out_row = out.ptr<cv::Vec3b>(y);
            for (int x = 0; x < output_size.width; ++x) {
                const float u = (x + 0.5f) * to_working_x - 0.5f;
                const int u0 = static_cast<int>(std::floor(u));
                const int q_x0 = std::clamp(u0, 0, b_prime.cols - 1), q_x1 = std::clamp(u0 + 1, 0, b_prime.cols - 1);
                const float wx = u - u0;
                const int qx[4] = {q_x0, q_x1, q_x0, q_x1}, qy[4] = {q_y0, q_y0, q_y1, q_y1};
                const float w[4] = {(1 - wx) * (1 - wy), wx * (1 - wy), (1 - wx) * wy, wx * wy};
                float sum[3] = {0, 0, 0};
                cv::Vec2i last_offset(INT_MIN, INT_MIN);
                float last[3] = {0, 0, 0};
                for (int i = 0; i < 4; ++i) {
                    if (w[i] == 0.0f) continue;
                    const cv::Vec2i s = source_xy.at<cv::Vec2i>(qy[i], qx[i]);
                    // A coherent neighbour (s(q) - q the same) reads the same place: read it once.
                    const cv::Vec2i offset(s[0] - qx[i], s[1] - qy[i]);
                    if (offset != last_offset) {
                        const float ax = (offset[0] + u + 0.5f) * to_full_x - 0.5f;
                        const float ay = (offset[1] + v + 0.5f) * to_full_y - 0.5f;
                        if (colour)
                            sampleBilinear<3>(detail, ax, ay, last);
                        else
                            sampleBilinear<1>(detail, ax, ay, last);
                        last_offset = offset;
                    }
                    for (int c = 0; c < 3; ++c) sum[c] += w[i] * last[colour ? c : 0];
                }
                const float gain = colour ? 1.0f : luminance_gain;
                for (int c = 0; c < 3; ++c) out_row[x][c] = cv::saturate_cast<uchar>(base_row[x][c] + gain * sum[c]);
            }
        }
    });
    return out;
}

}  // namespace analogies

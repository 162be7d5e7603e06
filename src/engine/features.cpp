#include "engine/features.hpp"

#include <algorithm>
#include <cmath>

#include "engine/huge_pages.hpp"
#include "engine/workers.hpp"

namespace analogies {
namespace {

// Square Gaussian weights of a (2r+1)^2 block with sigma = half the block width, summing to 1,
// returned as their square roots so that they can be folded into the stored values.
template <size_t N>
std::array<float, N> sqrtGaussianBlock(int radius) {
    const double sigma = (2 * radius + 1) / 2.0;
    std::array<double, N> w{};
    double total = 0.0;
    for (int dy = -radius, i = 0; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx, ++i) {
            w[i] = std::exp(-(dx * dx + dy * dy) / (2.0 * sigma * sigma));
            total += w[i];
        }
    std::array<float, N> out{};
    for (size_t i = 0; i < N; ++i) out[i] = static_cast<float>(std::sqrt(w[i] / total));
    return out;
}

inline int clampIndex(int v, int size) { return std::min(std::max(v, 0), size - 1); }

}  // namespace

FeatureLayout::FeatureLayout(bool has_coarser_level, float unfiltered_weight)
    : has_coarser_(has_coarser_level),
      fine_weight_(sqrtGaussianBlock<25>(2)),
      coarse_weight_(sqrtGaussianBlock<9>(1)) {
    for (size_t i = 0; i < fine_weight_.size(); ++i) unfiltered_block_weight_[i] = unfiltered_weight * fine_weight_[i];
}

void FeatureLayout::gather(const LevelPlanes& planes, int x, int y, float* out) const {
    const int w = planes.unfiltered.cols, h = planes.unfiltered.rows;
    int xs[5], rows[5];
    for (int k = 0; k < 5; ++k) {
        xs[k] = clampIndex(x + k - 2, w);
        rows[k] = clampIndex(y + k - 2, h);
    }
    for (int j = 0; j < 5; ++j) {
        const float* row = planes.unfiltered.ptr<float>(rows[j]);
        for (int i = 0; i < 5; ++i) *out++ = unfiltered_block_weight_[j * 5 + i] * row[xs[i]];
    }
    for (const Offset& o : kCausalOffsets) {
        const int i = o.dx + 2, j = o.dy + 2;
        *out++ = fine_weight_[j * 5 + i] * planes.filtered.ptr<float>(rows[j])[xs[i]];
    }
    if (!has_coarser_) return;
    const int cw = planes.coarse_unfiltered.cols, ch = planes.coarse_unfiltered.rows;
    int cxs[3], crows[3];
    for (int k = 0; k < 3; ++k) {
        cxs[k] = clampIndex(x / 2 + k - 1, cw);
        crows[k] = clampIndex(y / 2 + k - 1, ch);
    }
    for (const cv::Mat* plane : {&planes.coarse_unfiltered, &planes.coarse_filtered})
        for (int j = 0; j < 3; ++j) {
            const float* row = plane->ptr<float>(crows[j]);
            for (int i = 0; i < 3; ++i) *out++ = coarse_weight_[j * 3 + i] * row[cxs[i]];
        }
}

cv::Mat FeatureLayout::gatherAll(const LevelPlanes& planes, int step) const {
    const int w = planes.unfiltered.cols, pixels = w * planes.unfiltered.rows;
    cv::Mat vectors = hugePageMat((pixels + step - 1) / step, dims(), CV_32F);
    parallelForRanges(vectors.rows, [&](int begin, int end) {
        for (int i = begin; i < end; ++i) gather(planes, i * step % w, i * step / w, vectors.ptr<float>(i));
    });
    return vectors;
}

}  // namespace analogies

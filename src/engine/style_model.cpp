#include "engine/style_model.hpp"

#include <algorithm>
#include <atomic>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "engine/huge_pages.hpp"
#include "engine/pyramid.hpp"
#include "engine/timing.hpp"

namespace analogies {
namespace {

std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

void requireFits(InputError::Subject subject, cv::Size size, int levels) {
    if (fitsLevels(size, levels)) return;
    const char* what = subject == InputError::Subject::Target ? "the target" : "the example pair";
    throw InputError(subject, std::string(what) + " is too small for " + std::to_string(levels) +
                                " pyramid levels: " + sizeText(size) + " gives a coarsest level of " +
                                sizeText(levelSize(size, levels, 1)) + ", and at least " +
                                std::to_string(kMinCoarsestSide_px) + " px are needed on its short side");
}

cv::Mat luminance(const cv::Mat& bgr8) {
    cv::Mat y;
    cv::extractChannel(bgrToYiq(bgr8), y, 0);
    return y;
}

// F_l(q) of every q, projected by the level's PCA, a row each in scan-line order. The vectors
// themselves are gathered one at a time and not kept.
cv::Mat projectedSourceVectors(const SourceLevel& level) {
    const int w = level.width(), h = level.height();
    cv::Mat projected = hugePageMat(w * h, level.pca.outputDims(), CV_32F);
    cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& range) {
        float vector[FeatureLayout::kFineDims + FeatureLayout::kCoarseDims];
        for (int y = range.start; y < range.end; ++y)
            for (int x = 0; x < w; ++x) {
                level.layout.gather(level.planes, x, y, vector);
                level.pca.project(vector, projected.ptr<float>(y * w + x));
            }
    });
    return projected;
}

}  // namespace

int levelsFor(cv::Size target_size, const AnalogyParams& params) {
    const int levels = params.levels > 0 ? params.levels : defaultLevels(target_size);
    if (levels < 1 || levels > kMaxLevels)
        throw InputError(InputError::Subject::Target, "levels must be in 1.." + std::to_string(kMaxLevels));
    requireFits(InputError::Subject::Target, target_size, levels);
    return levels;
}

cv::Size workingSizeFor(cv::Size example_size, cv::Size target_size, float example_scale) {
    const double long_side = std::max(example_size.width, example_size.height);
    const double limit = example_scale * std::max(target_size.width, target_size.height);
    if (long_side <= limit) return example_size;
    const double f = limit / long_side;
    return {std::max(1, static_cast<int>(std::lround(example_size.width * f))),
            std::max(1, static_cast<int>(std::lround(example_size.height * f)))};
}

StyleModel::StyleModel(const cv::Mat& a, const cv::Mat& a_prime, cv::Size target_size,
                       const LumaStats& target_luma, const AnalogyParams& params,
                       const std::function<void(const StyleModel&)>& with_coarse_levels) {
    const auto start = Clock::now();
    CV_Assert(a.type() == CV_8UC3 && a_prime.type() == CV_8UC3);
    if (a.size() != a_prime.size())
        throw InputError(InputError::Subject::Example, "A is " + sizeText(a.size()) + " but A' is " + sizeText(a_prime.size()) +
                                    ": the example pair must have one size");
    const int levels = levelsFor(target_size, params);

    const cv::Size working = workingSizeFor(a.size(), target_size, params.example_scale);
    cv::Mat a_work = a, ap_work = a_prime;
    if (working != a.size()) {
        cv::resize(a, a_work, working, 0, 0, cv::INTER_AREA);
        cv::resize(a_prime, ap_work, working, 0, 0, cv::INTER_AREA);
    }
    requireFits(InputError::Subject::Example, working, levels);
    a_prime_bgr_ = ap_work;

    cv::Mat a_y = luminance(a_work), ap_y = luminance(ap_work);
    if (params.remap_luminance) {
        const LumaStats a_stats = measureLuma(a_y);
        a_y = remapLuma(a_y, a_stats, target_luma);
        ap_y = remapLuma(ap_y, a_stats, target_luma);
    }
    const Pyramid a_pyr = gaussianPyramid(a_y, levels), ap_pyr = gaussianPyramid(ap_y, levels);

    levels_.reserve(levels);
    for (int i = 0; i < levels; ++i) {
        LevelPlanes planes{a_pyr[i], ap_pyr[i], {}, {}};
        if (i > 0) {
            planes.coarse_unfiltered = a_pyr[i - 1];
            planes.coarse_filtered = ap_pyr[i - 1];
        }
        levels_.push_back({planes, FeatureLayout(i > 0), {}, {}});
    }
    // The levels are independent, so they are built side by side, the finest (three quarters of
    // the work) first; the loops inside each build then run on its one thread. Once every
    // coarser level is ready, `with_coarse_levels` runs beside the finest level's build.
    std::atomic<int> coarse_left{levels - 1};
    cv::parallel_for_(cv::Range(0, levels), [&](const cv::Range& range) {
        for (int k = range.start; k < range.end; ++k) {
            const int i = levels - 1 - k;
            SourceLevel& level = levels_[i];
            const int pixels = level.width() * level.height();
            level.pca = PcaProjection(level.layout.gatherAll(level.planes, PcaProjection::fitStep(pixels)),
                                      params.pca_dims);
            level.index = std::make_unique<AnnIndex>(projectedSourceVectors(level), params.ann_eps,
                                                      params.ann_leaves);
            if (i < levels - 1 && coarse_left.fetch_sub(1, std::memory_order_acq_rel) == 1 && with_coarse_levels)
                with_coarse_levels(*this);
        }
    }, levels);
    build_ms_ = msSince(start);
}

}  // namespace analogies

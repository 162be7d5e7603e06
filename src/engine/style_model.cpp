#include "engine/style_model.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "engine/huge_pages.hpp"
#include "engine/structure.hpp"
#include "engine/workers.hpp"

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

// F_l(q) of every q, projected by the level's PCA, a row each in scan-line order. The vectors
// themselves are gathered one at a time and not kept.
cv::Mat projectedSourceVectors(const SourceLevel& level) {
    const int w = level.width(), h = level.height();
    cv::Mat projected = hugePageMat(w * h, level.pca.outputDims(), CV_32F);
    parallelForRanges(h, [&](int begin, int end) {
        float vector[FeatureLayout::kFineDims + FeatureLayout::kCoarseDims];
        for (int y = begin; y < end; ++y)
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

StyleModel::StyleModel(const cv::Mat& a, const cv::Mat& a_prime, cv::Size target_size, const AnalogyParams& params)
    : params_(params) {
    CV_Assert(a.type() == CV_8UC3 && a_prime.type() == CV_8UC3);
    if (a.size() != a_prime.size())
        throw InputError(InputError::Subject::Example, "A is " + sizeText(a.size()) + " but A' is " +
                                                           sizeText(a_prime.size()) +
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

    const cv::Mat a_y = luminance(a_work);
    example_luma_ = measureLuma(a_y);
    addLevels(gaussianPyramid(a_y, levels), gaussianPyramid(luminance(ap_work), levels));
}

void StyleModel::addLevels(const Pyramid& a_pyramid, const Pyramid& ap_pyramid) {
    const int levels = static_cast<int>(a_pyramid.size());
    levels_.reserve(levels);
    for (int i = 0; i < levels; ++i) {
        LevelPlanes planes{a_pyramid[i], ap_pyramid[i], {}, {}};
        if (i > 0) {
            planes.coarse_unfiltered = a_pyramid[i - 1];
            planes.coarse_filtered = ap_pyramid[i - 1];
        }
        const float unfiltered_weight = carriesStructure(params_.structure) ? StructureGuide::kUnfilteredWeight : 1.0f;
        levels_.push_back({planes, FeatureLayout(i > 0, unfiltered_weight), {}, {}});
    }
}

void StyleModel::indexLevel(int index) {
    SourceLevel& level = levels_[index];
    const int pixels = level.width() * level.height();
    level.pca = PcaProjection(level.layout.gatherAll(level.planes, PcaProjection::fitStep(pixels)), params_.pca_dims);
    level.index = std::make_unique<AnnIndex>(projectedSourceVectors(level), params_.ann_eps, params_.ann_leaves);
}

void StyleModel::indexAllLevels() {
    parallelFor(levels(), [&](int k) { indexLevel(levels() - 1 - k); });
}

// The planes of every level (the coarser pair of a level is the level before it), then each
// level's PCA and index.
void StyleModel::write(ModelSink& sink) const {
    // First: the feature layout of every level depends on it.
    writeValue<int32_t>(sink, static_cast<int32_t>(params_.structure));
    writeValue<int32_t>(sink, levels());
    for (const SourceLevel& level : levels_) {
        CV_Assert(level.index);
        writeMat(sink, level.planes.unfiltered);
        writeMat(sink, level.planes.filtered);
    }
    for (const SourceLevel& level : levels_) {
        level.pca.write(sink);
        level.index->write(sink);
    }
    writeMat(sink, a_prime_bgr_);
    writeValue(sink, example_luma_);
    // The settings indexLevel reads, field by field: the struct's padding would make the bytes
    // differ from run to run.
    writeValue<int32_t>(sink, params_.pca_dims);
    writeValue(sink, params_.ann_eps);
    writeValue<int32_t>(sink, params_.ann_leaves);
}

StyleModel StyleModel::read(ModelSource& source) {
    StyleModel model;
    const auto structure = readValue<int32_t>(source);
    if (structure < 0 || structure > static_cast<int32_t>(StructureMode::Flat))
        throw ModelFormatError("a structure setting of " + std::to_string(structure));
    model.params_.structure = static_cast<StructureMode>(structure);
    const auto levels = readValue<int32_t>(source);
    if (levels < 1 || levels > kMaxLevels) throw ModelFormatError("a model of " + std::to_string(levels) + " levels");
    Pyramid a_pyramid, ap_pyramid;
    for (int i = 0; i < levels; ++i) {
        a_pyramid.push_back(readMat(source));
        ap_pyramid.push_back(readMat(source));
        const cv::Mat& a = a_pyramid.back();
        if (a.type() != CV_32F || a.empty() || ap_pyramid.back().size() != a.size() ||
            ap_pyramid.back().type() != CV_32F || (i > 0 && levelSize(a.size(), 2, 1) != a_pyramid[i - 1].size()))
            throw ModelFormatError("not a pyramid of luminance planes");
    }
    model.addLevels(a_pyramid, ap_pyramid);
    for (SourceLevel& level : model.levels_) {
        level.pca = PcaProjection::read(source);
        level.index = std::make_unique<AnnIndex>(AnnIndex::read(source));
        if (level.pca.inputDims() != level.layout.dims() || level.index->dims() != level.pca.outputDims() ||
            level.index->size() != level.width() * level.height())
            throw ModelFormatError("a level whose PCA or index does not fit its planes");
    }
    model.a_prime_bgr_ = readMat(source);
    model.example_luma_ = readValue<LumaStats>(source);
    model.params_.pca_dims = readValue<int32_t>(source);
    model.params_.ann_eps = readValue<float>(source);
    model.params_.ann_leaves = readValue<int32_t>(source);
    if (model.a_prime_bgr_.type() != CV_8UC3 || model.a_prime_bgr_.size() != model.finest().planes.unfiltered.size())
        throw ModelFormatError("A' in colour does not fit the finest level");
    return model;
}

}  // namespace analogies

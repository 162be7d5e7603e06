#include "engine/temporal_synthesizer.hpp"

#include <optional>

#include "engine/image_analogy.hpp"
#include "engine/pyramid.hpp"
#include "engine/timing.hpp"

namespace analogies {
namespace {

bool samePreparation(const AnalogyParams& a, const AnalogyParams& b) {
    return a.levels == b.levels && a.pca_dims == b.pca_dims && a.ann_eps == b.ann_eps &&
           a.ann_leaves == b.ann_leaves &&
           a.remap_luminance == b.remap_luminance && a.example_scale == b.example_scale && a.color == b.color;
}

}  // namespace

std::array<long, kPixelModes> FrameStats::modePixels() const {
    std::array<long, kPixelModes> total{};
    for (const LevelStats& l : levels)
        for (int m = 0; m < kPixelModes; ++m) total[m] += l.mode_pixels[m];
    return total;
}

std::array<long, kPixelModes> FrameStats::finestModePixels() const {
    std::array<long, kPixelModes> total{};
    if (!levels.empty())
        for (int m = 0; m < kPixelModes; ++m) total[m] = levels.back().mode_pixels[m];
    return total;
}

double FrameStats::modeShare(PixelMode mode) const {
    const std::array<long, kPixelModes> pixels = modePixels();
    long all = 0;
    for (long p : pixels) all += p;
    return all ? static_cast<double>(pixels[static_cast<int>(mode)]) / all : 0.0;
}

TemporalSynthesizer::TemporalSynthesizer(cv::Mat a, cv::Mat a_prime, const TemporalParams& params)
    : a_(std::move(a)), a_prime_(std::move(a_prime)), params_(params) {}

TemporalSynthesizer::~TemporalSynthesizer() = default;

void TemporalSynthesizer::reset() {
    previous_.clear();
    model_.reset();
}

void TemporalSynthesizer::setParams(const TemporalParams& params) {
    if (!samePreparation(params.analogy, params_.analogy)) reset();
    if (params.temporal != params_.temporal) previous_.clear();
    params_ = params;
}

FrameResult TemporalSynthesizer::process(const cv::Mat& frame) {
    CV_Assert(frame.type() == CV_8UC3);
    const auto start = Clock::now();
    FrameResult result;
    FrameStats& stats = result.stats;
    stats.frame = frame_++;

    const cv::Mat b_y = targetLuminance(frame);
    if (model_ && frame.size() != shot_size_) reset();
    const bool first = !params_.temporal || previous_.empty();
    const int levels = model_ ? model_->levels() : levelsFor(frame.size(), params_.analogy);
    stats.first = first;
    stats.levels.resize(levels);

    const Pyramid b_pyr = gaussianPyramid(b_y, levels);
    std::vector<Level> current(levels);
    std::vector<cv::Mat> level_motion(levels);  // each level's displacement, where motion was estimated
    cv::Mat modes;
    auto synthesize = [&](const StyleModel& model, int i) {
        Level& level = current[i];
        level.unfiltered = b_pyr[i];
        level.unfiltered.convertTo(level.unfiltered_u8, CV_8U);
        LevelPlanes target{b_pyr[i], b_pyr[i].clone(), {}, {}};
        if (i > 0) {
            target.coarse_unfiltered = b_pyr[i - 1];
            target.coarse_filtered = current[i - 1].filtered;
        }
        std::optional<MotionField> motion;
        std::optional<PreviousLevel> previous;
        if (!first) {
            const auto motion_start = Clock::now();
            const bool from_coarser = params_.motion_search == MotionSearch::CoarseToFine && i > 0;
            motion = estimateMotion(level.unfiltered_u8, previous_[i].unfiltered_u8, params_.coherence.n,
                                    params_.motion_smoothness, from_coarser ? level_motion[i - 1] : cv::Mat());
            level_motion[i] = motion->displacement;
            stats.levels[i].motion_ms = msSince(motion_start);
            previous.emplace(PreviousLevel{previous_[i].unfiltered, previous_[i].filtered, previous_[i].source_map,
                                           *motion, params_.coherence});
        }
        synthesizeLevel(model.level(i), target, level.source_map, modes,
                        coherenceFactor(params_.analogy.kappa, i + 1, levels), previous ? &*previous : nullptr,
                        stats.levels[i]);
        level.filtered = target.filtered;
    };
    int synthesised = 0;
    if (!model_) {
        // A new shot: its coarse levels are synthesised while the finest level's index is built.
        model_ = std::make_unique<StyleModel>(a_, a_prime_, frame.size(), measureLuma(b_y), params_.analogy,
                                              [&](const StyleModel& coarse) {
                                                  for (; synthesised < levels - 1; ++synthesised)
                                                      synthesize(coarse, synthesised);
                                              });
        shot_size_ = frame.size();
        stats.build_ms = model_->buildMs();
    }
    for (; synthesised < levels; ++synthesised) synthesize(*model_, synthesised);
    for (const LevelStats& l : stats.levels) {
        stats.motion_ms += l.motion_ms;
        stats.synthesis_ms += l.synthesis_ms;
    }
    result.output = composeOutput(*model_, current.back().source_map, frame, current.back().filtered,
                                  params_.analogy.color);
    result.modes = modes;
    result.source_map = sourceMapToXY(current.back().source_map, model_->finest().width());
    previous_ = std::move(current);
    stats.total_ms = msSince(start);
    return result;
}

}  // namespace analogies

#include "engine/temporal_synthesizer.hpp"

#include <optional>

#include "engine/output.hpp"
#include "engine/pyramid.hpp"
#include "engine/settings.hpp"
#include "engine/structure.hpp"
#include "engine/timing.hpp"
#include "engine/workers.hpp"

namespace analogies {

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

TemporalSynthesizer::TemporalSynthesizer(cv::Mat a, cv::Mat a_prime, const TemporalParams& params,
                                         StyleModelStore* store)
    : a_(std::move(a)),
      a_prime_(std::move(a_prime)),
      params_(params),
      store_(store),
      cuts_(params.cuts),
      motion_(params.coherence.n, params.motion_smoothness, params.motion_search),
      workers_(std::make_unique<Workers>(params.analogy.threads)) {
    if (params.label_classes > 0) labels_.emplace(params.label_classes);
}

TemporalSynthesizer::~TemporalSynthesizer() = default;

void TemporalSynthesizer::reset() {
    has_previous_ = false;
    to_model_.reset();
    shot_mean_.reset();
    if (labels_) labels_->newShot();
}

void TemporalSynthesizer::setParams(const TemporalParams& params) {
    if (differAt(params, params_, SettingEffect::NewShot)) reset();
    if (params.temporal != params_.temporal) has_previous_ = false;
    if (params.label_classes != params_.label_classes) {
        labels_.reset();
        if (params.label_classes > 0) labels_.emplace(params.label_classes);
        has_previous_ = false;
    }
    cuts_.setParams(params.cuts);
    if (params.coherence.n != params_.coherence.n || params.motion_smoothness != params_.motion_smoothness ||
        params.motion_search != params_.motion_search)
        motion_ = MotionEstimator(params.coherence.n, params.motion_smoothness, params.motion_search);
    if (params.analogy.threads != params_.analogy.threads) workers_ = std::make_unique<Workers>(params.analogy.threads);
    params_ = params;
}

std::unique_ptr<StyleModel> TemporalSynthesizer::findModel(cv::Size frame_size, FrameStats& stats) {
    if (!pair_hash_) pair_hash_ = pairHash(a_, a_prime_);
    const StyleModelKey key = styleModelKey(*pair_hash_, a_.size(), frame_size, params_.analogy);
    if (model_ && key == model_key_) return nullptr;
    const auto start = Clock::now();
    model_.reset();
    model_key_ = key;
    if (store_) model_ = store_->find(key);
    stats.model_loaded = model_ != nullptr;
    stats.build_ms = msSince(start);
    return model_ ? nullptr : std::make_unique<StyleModel>(a_, a_prime_, frame_size, params_.analogy);
}

FrameResult TemporalSynthesizer::process(const cv::Mat& input) {
    CV_Assert(input.type() == CV_8UC3);
    const WorkersInUse use(*workers_);
    const auto start = Clock::now();
    FrameResult result;
    FrameStats& stats = result.stats;
    stats.frame = frame_++;

    if (input.size() != shot_size_) reset();
    if (params_.temporal && params_.cuts.enabled) {
        stats.cut = cuts_.startsShot(input) && has_previous_;  // after a reset by hand, no cut is said
        if (stats.cut) reset();
    } else {
        cuts_.reset();  // turned on again, it compares with none of the frames before
    }
    shot_size_ = input.size();
    const cv::Mat frame = labels_ ? labels_->labelled(input) : input;
    stats.labels_made = labels_ && labels_->made();
    std::unique_ptr<StyleModel> building = findModel(frame.size(), stats);
    const StyleModel& model = building ? *building : *model_;
    const int levels = model.levels();
    const cv::Mat b_y = luminance(frame);
    const bool structure = carriesStructure(params_.analogy.structure);
    if (structure && !shot_mean_) shot_mean_ = cv::mean(b_y)[0];
    // What is matched: B's luminance, in local tone where structure is carried (motion reads B's own).
    std::optional<LocalTone> tone;
    if (structure) tone.emplace(b_y, *shot_mean_, params_.analogy.structure == StructureMode::Flat);
    const cv::Mat& b_matched = tone ? tone->toned() : b_y;
    if (!to_model_)
        to_model_ =
            params_.analogy.remap_luminance ? LumaMap::between(measureLuma(b_matched), model.exampleLuma()) : LumaMap{};
    const bool first = !params_.temporal || !has_previous_;
    stats.first = first;
    stats.levels.resize(levels);

    // B's pyramid in its own grey levels for motion, and mapped onto A's for matching; coh's
    // tau, in B's grey levels, is mapped alike (local tone multiplies B's detail, its noise too).
    gaussianPyramid(b_y, levels, b_pyramid_);
    if (structure) gaussianPyramid(b_matched, levels, matched_pyramid_);
    const Pyramid& matched = structure ? matched_pyramid_ : b_pyramid_;
    CoherenceThresholds thresholds = params_.coherence;
    thresholds.tau =
        static_cast<float>(thresholds.tau * to_model_->gain * (structure ? StructureGuide::kToneDetailGain : 1.0));
    current_.resize(levels);
    const bool coarser_candidates = params_.analogy.finest_candidate == FinestCandidate::Coarser && levels > 1;
    cv::Mat modes;
    auto synthesize = [&](const StyleModel& source, int i) {
        Level& level = current_[i];
        b_pyramid_[i].convertTo(level.unfiltered_u8, CV_8U);
        to_model_->apply(matched[i], level.unfiltered);
        level.unfiltered.copyTo(level.filtered);
        LevelPlanes target{level.unfiltered, level.filtered, {}, {}};
        if (i > 0) {
            target.coarse_unfiltered = current_[i - 1].unfiltered;
            target.coarse_filtered = current_[i - 1].filtered;
        }
        std::optional<PreviousLevel> previous;
        if (!first) {
            const auto motion_start = Clock::now();
            const MotionField& motion = motion_.estimate(i, level.unfiltered_u8, previous_[i].unfiltered_u8);
            stats.levels[i].motion_ms = msSince(motion_start);
            previous.emplace(PreviousLevel{previous_[i].unfiltered, previous_[i].filtered, previous_[i].source_map,
                                           motion, thresholds});
        }
        if (structure) kappaShare(level.unfiltered, level.kappa_share);
        synthesizeLevel(source.level(i), target, level.source_map, modes,
                        coherenceFactor(params_.analogy.kappa, i + 1, levels),
                        structure ? level.kappa_share : cv::Mat(), previous ? &*previous : nullptr, stats.levels[i],
                        coarser_candidates && i == levels - 1 ? &current_[i - 1].source_map : nullptr);
    };
    int synthesised = 0;
    if (building) {
        // A new model: the finest level's index (three quarters of the work) is built beside the
        // coarse levels', and the coarse levels of this frame are synthesised meanwhile.
        const auto build_start = Clock::now();
        parallelFor(2, [&](int task) {
            if (task == 0) {
                building->indexLevel(levels - 1);
                return;
            }
            for (int i = 0; i < levels - 1; ++i) building->indexLevel(i);
            for (; synthesised < levels - 1; ++synthesised) synthesize(*building, synthesised);
        });
        stats.build_ms += msSince(build_start);
    }
    for (; synthesised < levels; ++synthesised) synthesize(model, synthesised);
    for (const LevelStats& l : stats.levels) {
        stats.motion_ms += l.motion_ms;
        stats.synthesis_ms += l.synthesis_ms;
    }
    // B''s luminance is read in luminance mode only: style mode takes A''s colours.
    const bool luminance_mode = params_.analogy.color == ColorMode::Luminance;
    cv::Mat filtered_y;
    if (luminance_mode) {
        filtered_y = to_model_->inverse().apply(current_.back().filtered);
        if (tone) filtered_y = tone->invert(filtered_y);
    }
    result.output = composeOutput(model, current_.back().source_map, frame, filtered_y, params_.analogy.color);
    result.modes = modes;
    result.source_map = sourceMapToXY(current_.back().source_map, model.finest().width());
    const cv::Size working(model.finest().width(), model.finest().height());
    if (!detail_ || detail_->working() != working) detail_ = std::make_shared<PaintingDetail>(a_prime_, working);
    result.detail = detail_;
    // In luminance mode B''s luminance is A''s mapped back to B's grey levels (the remap's
    // inverse, and local tone's where structure is carried): A''s detail is scaled alike.
    if (luminance_mode)
        result.detail_luminance_gain =
            static_cast<float>(1.0 / (to_model_->gain * (tone ? StructureGuide::kToneDetailGain : 1.0)));
    std::swap(current_, previous_);
    has_previous_ = true;
    if (building) {
        if (store_) store_->keep(model_key_, *building);
        model_ = std::move(building);
    }
    stats.total_ms = msSince(start);
    return result;
}

cv::Mat outputAt(const FrameResult& result, cv::Size output_size) {
    if (output_size == result.output.size()) return result.output;
    CV_Assert(result.detail);
    return upsampleWithDetail(result.output, result.source_map, *result.detail, output_size,
                              result.detail_luminance_gain);
}

}  // namespace analogies

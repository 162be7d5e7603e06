// The seed paper's method for video (docs/ALGORITHM.md section 2): frames go in one at a time; the
// first frame (and the first after a reset) is plain Image Analogies, and every later frame
// estimates motion per level and copies, shortcut-searches or fully searches each pixel by its
// coherence degree. The batch `video` command and the live app drive this same object.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/detail_upsampler.hpp"
#include "engine/label_map.hpp"
#include "engine/level_synthesis.hpp"
#include "engine/params.hpp"
#include "engine/shot_cuts.hpp"
#include "engine/style_model.hpp"
#include "engine/style_model_store.hpp"
#include "engine/workers.hpp"

namespace analogies {

struct TemporalParams {
    AnalogyParams analogy;
    CoherenceThresholds coherence;                            // eps1 0.3, eps2 0.8, tau 6, n 5
    float motion_smoothness = 0.16f;                          // see estimateMotion; 0 is the paper's plain MAD
    MotionSearch motion_search = MotionSearch::CoarseToFine;  // Full: the paper's window at every level
    bool temporal = true;                                     // false: every frame alone (the --independent baseline)
    CutParams cuts;  // shot cuts found in the frames start a new shot (with temporal)
    // Texture by numbers: A is a label map of this many classes, and B is made into one where it
    // is not (label_map.hpp's LabelInput); 0: B as it is.
    int label_classes = 0;
};

struct FrameStats {
    int frame = 0;              // frames since construction, from 0
    bool first = false;         // synthesised as a first frame (start, reset, new size or cut)
    bool cut = false;           // a shot cut found in the frames starts a new shot here (not a reset by hand)
    double build_ms = 0.0;      // preparing the example pair (or loading it), on a shot's first frame
    bool model_loaded = false;  // the style model came from the store, not built
    bool labels_made = false;   // B was no label map and was made into one (texture by numbers)
    double motion_ms = 0.0;
    double synthesis_ms = 0.0;
    double total_ms = 0.0;
    std::vector<LevelStats> levels;  // coarsest first

    std::array<long, kPixelModes> modePixels() const;  // over all levels
    std::array<long, kPixelModes> finestModePixels() const;
    double modeShare(PixelMode mode) const;  // over all levels
};

struct FrameResult {
    cv::Mat output;      // B'_t, BGR 8-bit
    cv::Mat modes;       // finest level's PixelMode per pixel (CV_8U)
    cv::Mat source_map;  // finest level's s_t as (x, y) into A' at its working size (CV_32SC2)
    // What outputAt reads to write B' above the working size: A''s detail, and the gain on its
    // luminance (0: B' is in A''s colours, its detail added in colour).
    std::shared_ptr<const PaintingDetail> detail;
    float detail_luminance_gain = 0.0f;
    FrameStats stats;
};

// B' of a frame at `output_size`: where that is larger than the working size, with A''s detail
// at the output's scale (upsampleWithDetail).
cv::Mat outputAt(const FrameResult& result, cv::Size output_size);

class TemporalSynthesizer {
public:
    // a, a_prime: the example pair, BGR 8-bit, one size (checked on the first frame). store:
    // where style models are looked for before one is built and kept once built, or null; it
    // must outlive the synthesizer.
    TemporalSynthesizer(cv::Mat a, cv::Mat a_prime, const TemporalParams& params, StyleModelStore* store = nullptr);
    ~TemporalSynthesizer();

    // frame: BGR 8-bit; a frame of a new size, or one where a shot cut is found, starts a new
    // shot. Throws InputError.
    FrameResult process(const cv::Mat& frame);

    // The next frame is a first frame: the luminance remap is fitted to it again.
    void reset();

    const TemporalParams& params() const { return params_; }
    // Takes effect from the next frame. Thresholds, kappa and colour keep the temporal state;
    // anything that changes the example pair's preparation (levels, PCA, remap) resets it.
    void setParams(const TemporalParams& params);

private:
    struct Level {
        cv::Mat unfiltered;     // B_l (CV_32F)
        cv::Mat unfiltered_u8;  // B_l rounded, for motion estimation
        cv::Mat filtered;       // B'_l
        cv::Mat source_map;     // s_l
        cv::Mat kappa_share;    // where structure is carried: the share of kappa at each pixel
    };

    // model_ for frames of this size: kept if it is that model, else found in the store. Where
    // neither has it, returns a new model with no level indexed yet, for process to index.
    std::unique_ptr<StyleModel> findModel(cv::Size frame_size, FrameStats& stats);

    cv::Mat a_, a_prime_;
    TemporalParams params_;
    StyleModelStore* store_;
    std::optional<uint64_t> pair_hash_;
    std::unique_ptr<StyleModel> model_;
    StyleModelKey model_key_;
    cv::Size shot_size_;
    std::optional<LumaMap> to_model_;   // this shot's luminance onto A's statistics (its first frame's fit)
    std::optional<double> shot_mean_;   // this shot's first frame's mean luminance, for localTone
    std::optional<LabelInput> labels_;  // texture by numbers: B as the label map A is
    ShotCutDetector cuts_;
    MotionEstimator motion_;
    std::unique_ptr<Workers> workers_;              // params_.analogy.threads of them: what process() runs on
    std::shared_ptr<const PaintingDetail> detail_;  // A' at the model's working size, for outputAt

    // Buffers kept from frame to frame, as a shot keeps its size: B's pyramid, and the levels of
    // this frame and the previous one, swapped after each frame.
    Pyramid b_pyramid_;
    Pyramid matched_pyramid_;  // B in local tone, where structure is carried
    std::vector<Level> current_, previous_;
    bool has_previous_ = false;  // false: the next frame is a first frame
    int frame_ = 0;
};

}  // namespace analogies

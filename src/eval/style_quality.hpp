// Does a style keep the scene and take the style? The bars of the styles issue, measured on a
// clip at a working size: content and contrast of B' against B, texture of B' against A', the
// temporal figures against the frame-by-frame baseline, and for texture by numbers whether each
// pixel took its colour from a region of A' with its own label. Shared by `analogies eval style`
// and the quality tests.
#pragma once
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/label_map.hpp"
#include "engine/temporal_synthesizer.hpp"
#include "eval/clip_quality.hpp"
#include "eval/structure_quality.hpp"

namespace analogies {

// The bars (each figure's limit); the tests and eval style share them.
struct StyleBars {
    static constexpr double kContentMin = 0.80;  // ZNCC of blurred luminance, B' vs B
    static constexpr double kContrastMin = 0.6;  // std of blurred luminance, B' over B
    static constexpr double kTextureMax = 0.5;   // chi2(B', A') over chi2(B, A')
    static constexpr double kFlickerMax = TemporalBars::kFlickerMax;
    static constexpr double kWarpMax = TemporalBars::kWarpMax;
    static constexpr double kLabelsMin = 0.90;                               // texture by numbers: own-label share
    static constexpr double kBlurSigma_px = StructureBars::kCoarseSigma_px;  // for content and contrast
};

// Zero-mean normalised cross-correlation of the two images' luminances, Gaussian-blurred by
// StyleBars::kBlurSigma_px: is the scene still there? NaN where B is flat (no scene to keep).
double blurredContent(const cv::Mat& b, const cv::Mat& b_prime);
// The standard deviation of b_prime's blurred luminance over b's: is it still visible? NaN
// where B is flat.
double blurredContrast(const cv::Mat& b, const cv::Mat& b_prime);

using TextureHistogram = std::array<double, 40>;
// The normalised histogram of |Y - G_1.5 * Y|, one bin per grey level, 0 to 39 (larger values
// in the last bin): the image's fine texture, strokes and grain.
TextureHistogram textureHistogram(const cv::Mat& bgr);
// Chi-square distance, sum (p - q)^2 / (p + q) over the bins where p + q > 0.
double chiSquare(const TextureHistogram& p, const TextureHistogram& q);

// Share of the pixels whose whole 5x5 neighbourhood has one label (the unambiguous ones) that
// copied a pixel of A' whose label in A is their own (NaN where no pixel is unambiguous). b_labels: the target's label
// map; a_labels: A's label map at the working size the source map points into; source_map: CV_32SC2.
double ownLabelShare(const cv::Mat& b_labels, const cv::Mat& a_labels, const cv::Mat& source_map,
                     const LabelClasses& classes);

struct StyleQuality {
    int frames = 0;
    // Means over the frames where each is defined; NaN (undefined) where it is in none: a flat
    // clip has no content, contrast or structure to keep, and a baseline that does not flicker
    // or warp gives no ratio.
    double content = 0.0, contrast = 0.0;
    double texture_output = 0.0, texture_input = 0.0;  // chi2(B', A') and chi2(B, A'), means
    double structure = 0.0;                            // fineStructure(B, B'), mean over frames
    FaceFigures faces;                                 // over every frame, where a detector was given
    double flicker_ratio = 0.0, warp_ratio = 0.0;
    std::optional<double> own_labels;  // texture by numbers only
    double median_frame_ms = 0.0;
    double copy_share = 0.0;

    double textureRatio() const {
        return texture_input > 0 ? texture_output / texture_input : std::numeric_limits<double>::quiet_NaN();
    }
};

// One figure of a StyleQuality against its bar.
struct StyleBar {
    const char* what;  // the figure's name in eval style's output
    double value;      // NaN: could not be measured, neither held nor missed
    bool at_least;     // the bar is a minimum (else a maximum)
    double limit;
    std::string why_undefined;  // what this input lacks where the value is NaN
    bool measured() const { return !std::isnan(value); }
    bool holds() const { return at_least ? value >= limit : value <= limit; }
};

// The bars that `q` is held to: a texture-by-numbers style's own labels, or content, contrast
// and texture; flicker and warping error where the temporal figures were run (warping error not
// for label maps); and the faces kept where faces were found.
std::vector<StyleBar> styleBars(const StyleQuality& q, bool temporal_figures);

// Runs the temporal method and the --independent baseline over `frames` (BGR 8-bit, one size).
// labels: the example pair is a label map (A) and its painting (A'), and `frames` are label maps
// drawn with these classes: the own-label share is measured too. Without `temporal_figures` the
// baseline and the reference flow are not run, and flicker and warp ratios are left at 0.
// faces: where given, the faces of every frame are measured (structure_quality.hpp).
StyleQuality evaluateStyle(const std::vector<cv::Mat>& frames, const cv::Mat& a, const cv::Mat& a_prime,
                           const TemporalParams& params, const std::optional<LabelClasses>& labels = {},
                           bool temporal_figures = true, FaceDetector* faces = nullptr);

}  // namespace analogies

// Carrying B's fine structure into B' (AnalogyParams::structure; docs/DEPARTURES.md, "Structure"):
// the eyes and mouth of a face, a lamp post, text. The paper's method matches B's luminance to
// A's, and A is the painting smoothed: a face, bright and of low contrast, falls wholly in the
// painting's sky or paper and comes out as one flat patch. Three changes, each measured:
// - local tone: B's luminance keeps a part of its large-scale tone and gains detail, so that a
//   bright face still spans A's darks and lights;
// - the fine 5x5 of the unfiltered image weighs more than the filtered neighbourhood in F_l(q),
//   so B's shapes steer the match more than the continuation of A''s strokes;
// - the coherence bias kappa falls where B has edges, so a stroke is not continued across them.
// StructureMode::Flat smooths B's faint texture (grain, grass) before the local tone raises its
// detail, for paintings of flat tones, where that texture would be painted with the strokes.
#pragma once
#include <opencv2/core.hpp>

namespace analogies {

struct StructureGuide {
    static constexpr double kToneBaseScale = 0.05;    // large-scale tone: Gaussian, sigma this share of the long side
    static constexpr double kToneBaseKept = 0.3;      // share of the large-scale tone's contrast kept
    static constexpr double kToneDetailGain = 2.0;    // gain on the detail above it
    static constexpr float kUnfilteredWeight = 3.0f;  // on the 5x5 of A_l / B_l in F_l(q): 9x in the squared distance
    static constexpr float kEdgeScale = 4.0f;         // gradient (grey levels a pixel) at which kappa halves
    // StructureMode::Flat: a bilateral filter of B's luminance before its detail is raised, so
    // that differences below about this many grey levels (grain, grass) are smoothed and edges kept.
    static constexpr double kFlatRange = 15.0;
    static constexpr double kFlatSpaceScale = 0.008;  // its spatial sigma, this share of the long side (2.6 px at 320)
};

// B's luminance in local tone: y' = mean + kToneBaseKept (base - mean) + kToneDetailGain (y - base),
// base = y blurred at kToneBaseScale, mean the shot's mean luminance (fixed over a shot, as the
// luminance remap is); `flat`: the y of the detail term is B's luminance smoothed by the kFlat
// bilateral filter (the base is blurred from B's own).
// And back: in luminance colour mode B''s luminance is A''s, matched in that tone, so it is
// mapped back to B's before it is shown.
class LocalTone {
public:
    LocalTone(const cv::Mat& y, double mean, bool flat);  // y: CV_32F
    const cv::Mat& toned() const { return toned_; }
    cv::Mat invert(const cv::Mat& toned) const;

private:
    cv::Mat offset_;  // (kToneBaseKept - kToneDetailGain) base + (1 - kToneBaseKept) mean
    cv::Mat toned_;
};

// The share of kappa that holds at each pixel of one level's unfiltered plane (CV_32F, in A's
// grey levels): 1 / (1 + (|grad| / kEdgeScale)^2), the gradient smoothed over a pixel.
void kappaShare(const cv::Mat& unfiltered, cv::Mat& share);

}  // namespace analogies

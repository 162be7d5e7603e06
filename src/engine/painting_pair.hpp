// Example pairs from a painting alone (Image Analogies' "artistic filters", Hertzmann et al.
// 2001, section 4.3): A' is the painting and A the same painting with its strokes smoothed away,
// so that A : A' teaches how a plain picture becomes strokes.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace analogies {

enum class Smoothing {
    Gaussian,   // blur: softens strokes and edges alike
    Median,     // removes strokes, keeps edges
    Bilateral,  // edge-preserving: flattens texture inside regions, keeps their boundaries
    MeanShift,  // flattens into regions of one colour (pyrMeanShiftFiltering)
};

// What a style made from a painting alone takes by default (`style make --painting`, and a
// painting dropped on the live window): A' at most this long side, A median-smoothed this much.
constexpr int kPaintingMaxSide_px = 800;
constexpr int kStrokeRadius_px = 4;

// "gaussian", "median", "bilateral", "meanshift"; throws std::invalid_argument for any other.
Smoothing smoothingFromName(const std::string& name);
const std::vector<std::string>& smoothingNames();

// A from A' = painting (BGR 8-bit). radius_px: the size of the strokes to remove.
cv::Mat smoothPainting(const cv::Mat& painting, Smoothing how, int radius_px);

// Scaled down (area averaging) so that its long side is at most max_side_px; as it is if smaller.
cv::Mat fitLongSide(const cv::Mat& image, int max_side_px);

// The painting with its tones stretched so that its darkest and lightest 1 % reach black and
// white (one gain for all channels, so hues stay). A pale scan (a watercolour's paper, a faded
// print) otherwise teaches a washed-out B', or, in luminance mode, strokes exaggerated by the
// luminance remap.
cv::Mat stretchTones(const cv::Mat& painting);

}  // namespace analogies

// Texture by numbers (Hertzmann et al. 2001, section 4.4; the seed's flower field): a label map
// paints each region of an image in one of a few flat tones, so that A = labels of a painting,
// A' = the painting, and B = labels of a new scene give B' = the painting's textures laid out as
// B's regions. The classes are luminance bands (matching reads luminance only), each drawn as
// one grey level, evenly spaced from black to white.
#pragma once
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace analogies {

struct LabelClasses {
    std::vector<float> thresholds;  // ascending luminance bounds between classes (count - 1)
    int count() const { return static_cast<int>(thresholds.size()) + 1; }
    // Class k's grey level in a label map.
    int grey(int k) const { return count() > 1 ? (255 * k) / (count() - 1) : 0; }
    // The class of a grey level in a label map (the nearest class grey).
    int classOfGrey(int grey) const;
    // Classes to read a label map drawn with `classes` classes (its greys), not to draw one.
    static LabelClasses readingGreys(int classes);
};

// Classes of equal area over the image's smoothed luminance (its quantiles). image: BGR 8-bit.
LabelClasses fitLabelClasses(const cv::Mat& image, int classes);

// The share of an image's pixels that are not one of the classes' greys: near 0 for a label map
// drawn with them, large for a photo.
double offLabelShare(const cv::Mat& image, const LabelClasses& classes);

// The label map of an image (BGR 8-bit): smoothed so that regions are blobs, not noise, then
// each pixel drawn as its class's grey. BGR 8-bit out, like every image the engine takes.
cv::Mat labelMap(const cv::Mat& image, const LabelClasses& classes);

// What a texture-by-numbers style is shown: a label map passes as it is; other footage (a
// camera, a clip) is made into one, with classes fitted on a shot's first frame and kept for the
// shot, so that a region keeps its class from frame to frame.
class LabelInput {
public:
    explicit LabelInput(int classes) : classes_(classes) {}
    // frame: BGR 8-bit; returns the label map the style is to read.
    cv::Mat labelled(const cv::Mat& frame);
    void newShot() { decided_ = false; }
    int classes() const { return classes_; }
    bool made() const { return fitted_.has_value(); }  // this shot's frames are made into label maps

private:
    int classes_;
    bool decided_ = false;
    std::optional<LabelClasses> fitted_;
};

}  // namespace analogies

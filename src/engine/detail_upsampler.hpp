// B' at an output size above the working size, with the painting's own detail (docs/DEPARTURES.md,
// "Output size"). The synthesis runs at the working size, where A' is scaled down to match B; a
// plain upscale of B' repeats or blurs its pixels. Here each output pixel is B' upsampled plus
// the detail that A' has at the output's scale and loses at the working size, read through the
// source map: its four nearest working pixels each point into A' (s(q), moved by the output
// pixel's offset from q), and their readings are weighted bilinearly. Where the matches are
// coherent (a patch of A' copied whole) the four read one place, and the output is A' at the
// output's scale; at a seam between patches they blend. The live window does the same in
// shaders/frame.frag.
#pragma once
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <vector>

namespace analogies {

// A' and the working size its matches index, with the detail layers made from them.
class PaintingDetail {
public:
    // a_prime: A' at its own size, BGR 8-bit, at least 2x2; working: A''s working size.
    PaintingDetail(cv::Mat a_prime, cv::Size working);
    cv::Size working() const { return working_; }

    // A''s detail above the working size at `size` (at most A''s own; larger is A''s own): A'
    // scaled to `size`, less A' scaled to the working size (as StyleModel scales it) and back up.
    struct Layer {
        cv::Mat bgr;  // CV_32FC3
        cv::Mat y;    // its luminance, CV_32F
    };
    // The layer for an output `scale` times the working size. The last kKeptLayers sizes asked
    // for are kept: the window's panel and a recording each ask for their own.
    std::shared_ptr<const Layer> layerFor(double scale) const;
    static constexpr size_t kKeptLayers = 4;

private:
    cv::Mat a_prime_;
    cv::Size working_;
    mutable std::mutex mutex_;                                // guards kept_: outputs are made beside the synthesis
    mutable std::vector<std::shared_ptr<const Layer>> kept_;  // oldest first
};

// b_prime: B' at the working size, BGR 8-bit; source_xy: its source map, (x, y) into A' at its
// working size (CV_32SC2). luminance_gain: 0 adds A''s detail in colour (B' is A''s colours);
// above 0 adds only its luminance, times the gain (B' is A''s luminance in B's grey levels, with
// B's colours). An output of the working size is B' itself; a smaller one, B' scaled down.
cv::Mat upsampleWithDetail(const cv::Mat& b_prime, const cv::Mat& source_xy, const PaintingDetail& detail,
                           cv::Size output_size, float luminance_gain);

}  // namespace analogies

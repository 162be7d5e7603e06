// Painted keyframes: the clip's own frame N is A, the user's painting of it is A', and the
// analogy carries the painting through the clip. With several keyframes each frame between two of
// them is made from both, as Jamriška et al. 2019 do: forward from the keyframe before it and
// backward from the one after it, each with the seed paper's temporal coherence, mixed per pixel
// by how well each matches there and by how near each keyframe is. Frames before the first
// keyframe come backward from it, frames after the last forward from it; a keyframe's own frame is
// a first frame of its pair. With shot cuts found (TemporalParams::cuts), each shot uses only the
// keyframes inside it, and a shot with none the nearest keyframe's pair, forward from its first
// frame (docs/DEPARTURES.md, "Keyframes").
#pragma once
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/style_model_store.hpp"
#include "engine/temporal_synthesizer.hpp"

namespace analogies {

struct Keyframe {
    int frame = 0;     // the clip's frame it paints, counted from 0: that frame is its A
    cv::Mat painting;  // A': BGR 8-bit, the frame's size
};

// Frames kept by index where the caller chooses (memory, a file): the clip's frames, which the
// backward runs read out of order, and the backward results until the forward run mixes them in.
class FrameStore {
public:
    virtual ~FrameStore() = default;
    virtual void put(int index, const cv::Mat& frame) = 0;
    virtual cv::Mat get(int index) = 0;
};

// The patch mismatch of each pixel's match: the mean squared luminance difference over the 5x5
// around q in B and around s(q) in A (CV_32F). source_map: s as (x, y) into A, CV_32SC2.
cv::Mat matchError(const cv::Mat& b_bgr, const cv::Mat& a_bgr, const cv::Mat& source_map);

// The forward result's weight per pixel, in [0, 1], at `progress` of the way (0 to 1) from the
// keyframe before to the one after: each side counts in inverse proportion to its squared match
// error, and in proportion to its nearness.
cv::Mat forwardWeight(const cv::Mat& forward_error, const cv::Mat& backward_error, double progress);

class KeyframeSynthesizer {
public:
    // keyframes: sorted by frame, on distinct frames inside the clip. frames: the clip's frames
    // 0 .. frame_count - 1, BGR 8-bit, one size, already put. scratch: room for the backward
    // results of one stretch between keyframes. models: as TemporalSynthesizer's store.
    KeyframeSynthesizer(std::vector<Keyframe> keyframes, const TemporalParams& params, FrameStore& frames,
                        int frame_count, FrameStore& scratch, StyleModelStore* models = nullptr);
    ~KeyframeSynthesizer();

    // Told the progress of a backward run (frames done, of how many) before it is mixed in;
    // returns false to stop the run, and next() then returns false.
    using BackwardProgress = std::function<bool(int done, int of)>;
    // The next frame's result, in the clip's order (stats.frame is its index); false after the last.
    bool next(FrameResult& result, const BackwardProgress& on_backward = {});

private:
    // The stretch [first, last] of frames, inside one shot, that the same keyframes make: the one
    // before (or none, -1) forward from `first`, the one after (or none) backward.
    struct Stretch {
        int first = 0, last = 0;
        int before = -1, after = -1;
    };
    Stretch stretchOf(int frame) const;
    // False where on_backward stopped it.
    bool runBackward(const Stretch& stretch, const BackwardProgress& on_backward);
    std::unique_ptr<TemporalSynthesizer> synthesizerFor(int keyframe) const;

    std::vector<Keyframe> keyframes_;
    TemporalParams params_;
    FrameStore& frames_;
    int frame_count_;
    std::vector<int> shot_starts_;  // the first frame of each shot, from 0
    FrameStore& scratch_;
    StyleModelStore* models_;
    int next_ = 0;
    Stretch stretch_;
    std::unique_ptr<TemporalSynthesizer> forward_;
    cv::Mat forward_a_;  // the forward run's A: its keyframe's frame, read once a stretch
    std::vector<FrameStats> backward_stats_;  // of the stretch's frames, from its first
};

}  // namespace analogies

// Shot cuts found in the frames themselves (docs/DEPARTURES.md, "Shot cuts"; the papers have
// none): each frame is compared with the one before at 64 px wide, after the global shift
// between them is undone, by the structure (ZNCC of the gradients) and the colours (hue
// histogram) they share, both blind to a light's gain and offset. A cut is a distance far above
// the clip's own recent distances, so fast pans and shaky footage, whose every frame differs, do
// not count, and a light switched on does not.
#pragma once
#include <deque>
#include <opencv2/core.hpp>

namespace analogies {

struct CutParams {
    bool enabled = true;
    // A cut: the frame's distance at least this many times the clip's recent median distance
    // (raised to a floor for still footage).
    float threshold = 4.0f;
};

class ShotCutDetector {
public:
    explicit ShotCutDetector(const CutParams& params = {}) : params_(params) {}

    // Frames in order, BGR 8-bit, any size: true where this one starts a new shot. The first
    // frame, and the first of a new size, are no cut.
    bool startsShot(const cv::Mat& frame);
    // The next frame is compared with none.
    void reset();
    void setParams(const CutParams& params) { params_ = params; }

    // The last frame's distance over the recent median (what the threshold is compared with),
    // 0 for a frame compared with none.
    float lastScore() const { return last_score_; }

private:
    CutParams params_;
    cv::Size frame_size_;
    cv::Mat previous_y_, previous_gx_, previous_gy_, previous_hue_;
    double previous_rms_ = 0.0;  // its root mean square gradient
    std::deque<float> recent_;  // the last frames' distances
    float last_score_ = 0.0f;
};

}  // namespace analogies

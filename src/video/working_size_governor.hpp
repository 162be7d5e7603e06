// The live preview's working size where none is fixed (--size): the largest of a ladder of sizes,
// up to the source's own, whose synthesis keeps up with the source's frame rate. Each size is
// judged on the median time of kFramesJudged frames after the kFramesSettling that follow a
// change (a new size starts a new shot, whose first frames search everything): slower than
// kSlowShare of the frame period steps down; fast enough that the next size up would take under
// kFastShare of it steps up (predicted from its own time a pixel where it has been judged, else
// from this size's). The gap between the two shares, and a step's own figure, keep a size near
// the limit from going up and down.
#pragma once
#include <opencv2/core.hpp>
#include <vector>

namespace analogies {

class WorkingSizeGovernor {
public:
    static constexpr int kFramesSettling = 3, kFramesJudged = 10;
    static constexpr double kSlowShare = 0.95, kFastShare = 0.75;

    // source: the frames' size; fps: the source's rate; start: the first size (fitted to the
    // ladder: the largest step no larger).
    WorkingSizeGovernor(cv::Size source, double fps, cv::Size start);

    cv::Size size() const { return ladder_[step_]; }
    // False where size() was last judged too slow: the smallest step, on a machine too slow for it.
    bool keepsRate() const { return keeps_rate_; }
    // The synthesis time of a frame made at size(); true where size() has changed with it.
    bool observe(double synthesis_ms);

    // Long sides of the ladder's steps; each step keeps the source's aspect with even sides. None
    // below 240: at 160x120 every bundled style paints over a face some 75 px tall in a 640x480
    // camera (0-1 of 15 kept, bench quality --clip people), at 240x180 two keep most of them and
    // at 320x240 four (a face filling a webcam's frame is kept at any of these sizes).
    static constexpr int kLongSides_px[] = {240, 320, 400, 480, 640, 800, 960, 1280, 1920};

private:
    std::vector<cv::Size> ladder_;  // smallest first, none larger than the source
    size_t step_ = 0;
    double period_ms_;
    int seen_ = 0;  // frames since the last change
    bool keeps_rate_ = true;
    std::vector<double> times_ms_;
    std::vector<double> ms_per_pixel_;  // per step, as last judged there; 0: not yet
};

}  // namespace analogies

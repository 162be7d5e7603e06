#include "video/working_size_governor.hpp"

#include <algorithm>
#include <cmath>

#include "io/video_io.hpp"

namespace analogies {

namespace {

double median(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
}

}  // namespace

WorkingSizeGovernor::WorkingSizeGovernor(cv::Size source, double fps, cv::Size start)
    : period_ms_(1000.0 / std::max(1.0, fps)) {
    const int source_long = std::max(source.width, source.height);
    for (int long_side : kLongSides_px)
        if (long_side <= source_long) ladder_.push_back(evenSizeWithLongSide(source, long_side));
    if (ladder_.empty()) ladder_.push_back(source);
    ms_per_pixel_.assign(ladder_.size(), 0.0);
    const int start_long = std::max(start.width, start.height);
    for (size_t i = 0; i < ladder_.size(); ++i)
        if (std::max(ladder_[i].width, ladder_[i].height) <= start_long) step_ = i;
}

bool WorkingSizeGovernor::observe(double synthesis_ms) {
    if (++seen_ <= kFramesSettling) return false;
    times_ms_.push_back(synthesis_ms);
    if (static_cast<int>(times_ms_.size()) < kFramesJudged) return false;
    const double typical_ms = median(times_ms_);
    times_ms_.clear();
    ms_per_pixel_[step_] = typical_ms / ladder_[step_].area();
    keeps_rate_ = step_ > 0 || typical_ms <= kSlowShare * period_ms_;
    size_t next = step_;
    if (typical_ms > kSlowShare * period_ms_ && step_ > 0) {
        next = step_ - 1;
    } else if (step_ + 1 < ladder_.size()) {
        // The next step's own figure where it has been measured: its cost grows faster than its
        // pixels (A''s working size and the levels grow with it), so a step found too slow once
        // is not tried again on this step's figure.
        const double next_ms_per_pixel = ms_per_pixel_[step_ + 1] > 0 ? ms_per_pixel_[step_ + 1] : ms_per_pixel_[step_];
        if (next_ms_per_pixel * ladder_[step_ + 1].area() < kFastShare * period_ms_) next = step_ + 1;
    }
    if (next == step_) return false;
    step_ = next;
    seen_ = 0;
    return true;
}

}  // namespace analogies

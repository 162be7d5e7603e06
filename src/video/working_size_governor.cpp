#include "video/working_size_governor.hpp"

#include <algorithm>
#include <cmath>

namespace analogies {

namespace {

cv::Size withLongSide(cv::Size source, int long_side) {
    const double scale = static_cast<double>(long_side) / std::max(source.width, source.height);
    const auto even = [&](int side) { return std::max(2, 2 * static_cast<int>(std::lround(side * scale / 2))); };
    return {even(source.width), even(source.height)};
}

double median(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
}

}  // namespace

WorkingSizeGovernor::WorkingSizeGovernor(cv::Size source, double fps, cv::Size start)
    : period_ms_(1000.0 / std::max(1.0, fps)) {
    const int source_long = std::max(source.width, source.height);
    for (int long_side : kLongSides_px)
        if (long_side <= source_long) ladder_.push_back(withLongSide(source, long_side));
    if (ladder_.empty()) ladder_.push_back(source);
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
    size_t next = step_;
    if (typical_ms > kSlowShare * period_ms_ && step_ > 0) {
        next = step_ - 1;
    } else if (step_ + 1 < ladder_.size()) {
        const double more_pixels = static_cast<double>(ladder_[step_ + 1].area()) / ladder_[step_].area();
        if (typical_ms * more_pixels < kFastShare * period_ms_) next = step_ + 1;
    }
    if (next == step_) return false;
    step_ = next;
    seen_ = 0;
    return true;
}

}  // namespace analogies

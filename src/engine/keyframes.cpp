#include "engine/keyframes.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <utility>

#include "engine/color.hpp"
#include "engine/shot_cuts.hpp"

namespace analogies {
namespace {

constexpr int kPatchRadius = 2;  // the 5x5 of the seed paper's finest neighbourhood
// Added to both errors (a mean squared difference, in grey levels squared): where both sides
// match to within about 2 grey levels, nearness alone decides.
constexpr float kErrorFloor = 4.0f;

// A backward result as the scratch store keeps it: B, G, R, the RMS match error (0-255) and the
// pixel's search mode.
constexpr int kKeptChannels = 5;

cv::Mat keptResult(const FrameResult& result, const cv::Mat& error) {
    cv::Mat rms;
    cv::sqrt(error, rms);
    cv::Mat rms_u8;
    rms.convertTo(rms_u8, CV_8U);
    std::vector<cv::Mat> channels;
    cv::split(result.output, channels);
    channels.push_back(rms_u8);
    channels.push_back(result.modes);
    cv::Mat kept;
    cv::merge(channels, kept);
    return kept;
}

}  // namespace

cv::Mat matchError(const cv::Mat& b_bgr, const cv::Mat& a_bgr, const cv::Mat& source_map) {
    CV_Assert(source_map.type() == CV_32SC2 && source_map.size() == b_bgr.size());
    const cv::Mat yb = luminance(b_bgr), ya = luminance(a_bgr);
    cv::Mat error(b_bgr.size(), CV_32F);
    const int kArea = (2 * kPatchRadius + 1) * (2 * kPatchRadius + 1);
    for (int y = 0; y < yb.rows; ++y) {
        for (int x = 0; x < yb.cols; ++x) {
            const cv::Vec2i s = source_map.at<cv::Vec2i>(y, x);
            float sum = 0.0f;
            for (int dy = -kPatchRadius; dy <= kPatchRadius; ++dy) {
                const float* b_row = yb.ptr<float>(std::clamp(y + dy, 0, yb.rows - 1));
                const float* a_row = ya.ptr<float>(std::clamp(s[1] + dy, 0, ya.rows - 1));
                for (int dx = -kPatchRadius; dx <= kPatchRadius; ++dx) {
                    const float d =
                        b_row[std::clamp(x + dx, 0, yb.cols - 1)] - a_row[std::clamp(s[0] + dx, 0, ya.cols - 1)];
                    sum += d * d;
                }
            }
            error.at<float>(y, x) = sum / kArea;
        }
    }
    return error;
}

cv::Mat forwardWeight(const cv::Mat& forward_error, const cv::Mat& backward_error, double progress) {
    CV_Assert(forward_error.size() == backward_error.size() && forward_error.type() == CV_32F &&
              backward_error.type() == CV_32F);
    const float near_before = static_cast<float>(1.0 - progress), near_after = static_cast<float>(progress);
    cv::Mat weight(forward_error.size(), CV_32F);
    for (int y = 0; y < weight.rows; ++y) {
        const float* ef = forward_error.ptr<float>(y);
        const float* eb = backward_error.ptr<float>(y);
        float* w = weight.ptr<float>(y);
        for (int x = 0; x < weight.cols; ++x) {
            const float before = near_before / (ef[x] + kErrorFloor), after = near_after / (eb[x] + kErrorFloor);
            w[x] = before / (before + after);
        }
    }
    return weight;
}

KeyframeSynthesizer::KeyframeSynthesizer(std::vector<Keyframe> keyframes, const TemporalParams& params,
                                         FrameStore& frames, int frame_count, FrameStore& scratch,
                                         StyleModelStore* models)
    : keyframes_(std::move(keyframes)),
      params_(params),
      frames_(frames),
      frame_count_(frame_count),
      scratch_(scratch),
      models_(models) {
    CV_Assert(!keyframes_.empty());
    for (size_t i = 0; i < keyframes_.size(); ++i)
        CV_Assert(keyframes_[i].frame >= 0 && keyframes_[i].frame < frame_count_ &&
                  (i == 0 || keyframes_[i - 1].frame < keyframes_[i].frame));
    shot_starts_.push_back(0);
    if (params_.temporal && params_.cuts.enabled) {
        ShotCutDetector cuts(params_.cuts);
        for (int t = 0; t < frame_count_; ++t)
            if (cuts.startsShot(frames_.get(t))) shot_starts_.push_back(t);
    }
    params_.cuts.enabled = false;  // each run stays inside its shot
}

KeyframeSynthesizer::~KeyframeSynthesizer() = default;

KeyframeSynthesizer::Stretch KeyframeSynthesizer::stretchOf(int frame) const {
    const auto shot = std::upper_bound(shot_starts_.begin(), shot_starts_.end(), frame) - 1;
    const int shot_first = *shot, shot_last = shot + 1 == shot_starts_.end() ? frame_count_ - 1 : *(shot + 1) - 1;
    const auto byFrame = [](int f, const Keyframe& k) { return f < k.frame; };
    const auto inside = std::upper_bound(keyframes_.begin(), keyframes_.end(), shot_first - 1, byFrame);
    const auto beyond = std::upper_bound(keyframes_.begin(), keyframes_.end(), shot_last, byFrame);
    Stretch stretch;
    if (inside == beyond) {
        // No keyframe in this shot: the nearest one's pair, forward from the shot's first frame.
        const auto nearest =
            std::min_element(keyframes_.begin(), keyframes_.end(), [&](const Keyframe& x, const Keyframe& y) {
                return std::abs(x.frame - shot_first) < std::abs(y.frame - shot_first);
            });
        return {shot_first, shot_last, static_cast<int>(nearest - keyframes_.begin()), -1};
    }
    const auto after = std::upper_bound(inside, beyond, frame, byFrame);
    stretch.after = after == beyond ? -1 : static_cast<int>(after - keyframes_.begin());
    stretch.before = after == inside ? -1 : static_cast<int>(after - keyframes_.begin()) - 1;
    stretch.first = stretch.before < 0 ? shot_first : keyframes_[stretch.before].frame;
    stretch.last = stretch.after < 0 ? shot_last : keyframes_[stretch.after].frame - 1;
    return stretch;
}

std::unique_ptr<TemporalSynthesizer> KeyframeSynthesizer::synthesizerFor(int keyframe) const {
    const Keyframe& k = keyframes_[keyframe];
    return std::make_unique<TemporalSynthesizer>(frames_.get(k.frame), k.painting, params_, models_);
}

bool KeyframeSynthesizer::runBackward(const Stretch& stretch, const BackwardProgress& on_backward) {
    std::unique_ptr<TemporalSynthesizer> backward = synthesizerFor(stretch.after);
    const cv::Mat a = frames_.get(keyframes_[stretch.after].frame);
    // A keyframe's own frame is the forward run's alone: the backward run stops after it.
    const int stop = stretch.before < 0 ? stretch.first : stretch.first + 1;
    const int from = keyframes_[stretch.after].frame;
    backward_stats_.assign(stretch.last - stretch.first + 1, FrameStats{});
    for (int t = from; t >= stop; --t) {
        const cv::Mat b = frames_.get(t);
        const FrameResult result = backward->process(b);
        if (t <= stretch.last) {
            scratch_.put(t - stretch.first, keptResult(result, matchError(b, a, result.source_map)));
            backward_stats_[t - stretch.first] = result.stats;
        }
        if (on_backward && !on_backward(from - t + 1, from - stop + 1)) return false;
    }
    return true;
}

bool KeyframeSynthesizer::next(FrameResult& result, const BackwardProgress& on_backward) {
    if (next_ >= frame_count_) return false;
    const int t = next_++;
    if (t == 0 || t > stretch_.last) {
        stretch_ = stretchOf(t);
        if (stretch_.after >= 0 && !runBackward(stretch_, on_backward)) {
            next_ = frame_count_;
            return false;
        }
        forward_ = stretch_.before >= 0 ? synthesizerFor(stretch_.before) : nullptr;
        if (forward_) forward_a_ = frames_.get(keyframes_[stretch_.before].frame);
    }
    cv::Mat kept;
    std::vector<cv::Mat> backward(kKeptChannels);
    const bool has_backward = stretch_.after >= 0 && !(forward_ && t == stretch_.first);
    if (has_backward) {
        kept = scratch_.get(t - stretch_.first);
        cv::split(kept, backward);
    }
    if (!forward_) {
        cv::merge(std::vector<cv::Mat>(backward.begin(), backward.begin() + 3), result.output);
        result.modes = backward[4];
        result.source_map.release();
        result.stats = backward_stats_[t - stretch_.first];
    } else {
        const cv::Mat b = frames_.get(t);
        result = forward_->process(b);
        if (has_backward) {
            const cv::Mat forward_error = matchError(b, forward_a_, result.source_map);
            cv::Mat backward_error;
            backward[3].convertTo(backward_error, CV_32F);
            backward_error = backward_error.mul(backward_error);
            const double progress =
                static_cast<double>(t - stretch_.first) / (keyframes_[stretch_.after].frame - stretch_.first);
            const cv::Mat weight = forwardWeight(forward_error, backward_error, progress);
            cv::Mat forward_f, backward_f, weight3;
            result.output.convertTo(forward_f, CV_32FC3);
            cv::merge(std::vector<cv::Mat>(backward.begin(), backward.begin() + 3), backward_f);
            backward_f.convertTo(backward_f, CV_32FC3);
            cv::merge(std::vector<cv::Mat>(3, weight), weight3);
            cv::Mat mixed = backward_f + weight3.mul(forward_f - backward_f);
            mixed.convertTo(result.output, CV_8UC3);
            // Each pixel's search mode is that of the side that weighs more there.
            backward[4].copyTo(result.modes, weight < 0.5f);
        }
    }
    result.stats.frame = t;
    result.stats.cut = t > 0 && std::binary_search(shot_starts_.begin(), shot_starts_.end(), t);
    return true;
}

}  // namespace analogies

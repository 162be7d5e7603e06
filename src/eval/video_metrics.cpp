#include "eval/video_metrics.hpp"

#include <limits>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "engine/color.hpp"
#include "eval/metrics.hpp"

namespace analogies {
namespace {

cv::Mat grey8(const cv::Mat& bgr) {
    cv::Mat g;
    luminance(bgr).convertTo(g, CV_8U);
    return g;
}

}  // namespace

Flicker staticFlicker(const std::vector<cv::Mat>& input, const std::vector<cv::Mat>& output) {
    CV_Assert(input.size() == output.size());
    double sum = 0.0;
    Flicker result;
    for (size_t t = 1; t < input.size(); ++t) {
        cv::Mat a, b, change, spread;
        cv::blur(luminance(input[t]), a, cv::Size(3, 3), cv::Point(-1, -1), cv::BORDER_REPLICATE);
        cv::blur(luminance(input[t - 1]), b, cv::Size(3, 3), cv::Point(-1, -1), cv::BORDER_REPLICATE);
        cv::absdiff(a, b, change);
        cv::dilate(change, spread, cv::Mat::ones(3, 3, CV_8U), cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
        const cv::Mat still = spread < 2.0f;
        cv::Mat out_change;
        cv::absdiff(luminance(output[t]), luminance(output[t - 1]), out_change);
        sum += cv::sum(out_change.setTo(0, ~still))[0];
        result.static_pixels += cv::countNonZero(still);
    }
    result.mean_change = result.static_pixels ? sum / result.static_pixels : std::numeric_limits<double>::quiet_NaN();
    return result;
}

ReferenceFlow::ReferenceFlow(const std::vector<cv::Mat>& input) {
    cv::Ptr<cv::DISOpticalFlow> dis = cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
    for (size_t t = 1; t < input.size(); ++t) {
        const cv::Mat cur = grey8(input[t]), prev = grey8(input[t - 1]);
        cv::Mat backward, forward;
        dis->calc(cur, prev, backward);
        dis->calc(prev, cur, forward);
        cv::Mat mx(cur.size(), CV_32F), my(cur.size(), CV_32F), valid(cur.size(), CV_8U);
        for (int y = 0; y < cur.rows; ++y)
            for (int x = 0; x < cur.cols; ++x) {
                const cv::Vec2f f = backward.at<cv::Vec2f>(y, x);
                const float px = x + f[0], py = y + f[1];
                mx.at<float>(y, x) = px;
                my.at<float>(y, x) = py;
                bool ok = px >= 0 && py >= 0 && px <= cur.cols - 1 && py <= cur.rows - 1;
                if (ok) {
                    const cv::Vec2f g = forward.at<cv::Vec2f>(cvRound(py), cvRound(px));
                    const float ex = f[0] + g[0], ey = f[1] + g[1];
                    // Sundaram et al.'s consistency test: the round trip returns near its start.
                    ok = ex * ex + ey * ey <= 0.01f * (f.dot(f) + g.dot(g)) + 0.5f;
                }
                valid.at<uchar>(y, x) = ok ? 255 : 0;
            }
        map_x_.push_back(mx);
        map_y_.push_back(my);
        valid_.push_back(valid);
    }
}

double ReferenceFlow::warpingError(const std::vector<cv::Mat>& frames) const {
    CV_Assert(frames.size() == map_x_.size() + 1);
    double sum = 0.0;
    long count = 0;
    for (size_t t = 1; t < frames.size(); ++t) {
        cv::Mat warped, diff;
        cv::remap(luminance(frames[t - 1]), warped, map_x_[t - 1], map_y_[t - 1], cv::INTER_LINEAR,
                  cv::BORDER_REPLICATE);
        cv::absdiff(luminance(frames[t]), warped, diff);
        sum += cv::sum(diff.setTo(0, ~valid_[t - 1]))[0];
        count += cv::countNonZero(valid_[t - 1]);
    }
    return count ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

double ReferenceFlow::validShare() const {
    long valid = 0, all = 0;
    for (const cv::Mat& v : valid_) {
        valid += cv::countNonZero(v);
        all += static_cast<long>(v.total());
    }
    return all ? static_cast<double>(valid) / all : 0.0;
}

}  // namespace analogies

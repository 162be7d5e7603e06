#include "engine/color.hpp"

#include <opencv2/imgproc.hpp>

namespace analogies {
namespace {

// Rows give Y, I, Q from (B, G, R), in OpenCV's channel order.
const cv::Matx33f kBgrToYiq(0.114f, 0.587f, 0.299f,
                           -0.322f, -0.274f, 0.596f,
                            0.312f, -0.523f, 0.211f);

}  // namespace

cv::Mat bgrToYiq(const cv::Mat& bgr8) {
    CV_Assert(bgr8.type() == CV_8UC3);
    cv::Mat bgr, yiq;
    bgr8.convertTo(bgr, CV_32FC3);
    cv::transform(bgr, yiq, kBgrToYiq);
    return yiq;
}

cv::Mat yiqToBgr(const cv::Mat& yiq) {
    CV_Assert(yiq.type() == CV_32FC3);
    cv::Mat bgr, bgr8;
    cv::transform(yiq, bgr, kBgrToYiq.inv());
    bgr.convertTo(bgr8, CV_8UC3);
    return bgr8;
}

// Y alone, in one pass: the whole YIQ image in float first took 7 ms of a 640x480 frame.
cv::Mat luminance(const cv::Mat& bgr8) {
    CV_Assert(bgr8.type() == CV_8UC3);
    const float to_b = kBgrToYiq(0, 0), to_g = kBgrToYiq(0, 1), to_r = kBgrToYiq(0, 2);
    cv::Mat y(bgr8.size(), CV_32F);
    for (int row = 0; row < bgr8.rows; ++row) {
        const uchar* bgr = bgr8.ptr<uchar>(row);
        float* out = y.ptr<float>(row);
        for (int x = 0; x < bgr8.cols; ++x, bgr += 3) out[x] = to_b * bgr[0] + to_g * bgr[1] + to_r * bgr[2];
    }
    return y;
}

LumaStats measureLuma(const cv::Mat& y) {
    cv::Scalar mean, stddev;
    cv::meanStdDev(y, mean, stddev);
    return {mean[0], stddev[0]};
}

LumaMap LumaMap::between(const LumaStats& from, const LumaStats& to) {
    const double gain = from.stddev > 1e-6 && to.stddev > 1e-6 ? to.stddev / from.stddev : 1.0;
    return {gain, to.mean - gain * from.mean};
}

cv::Mat LumaMap::apply(const cv::Mat& y) const {
    cv::Mat out;
    apply(y, out);
    return out;
}

void LumaMap::apply(const cv::Mat& y, cv::Mat& out) const { y.convertTo(out, CV_32F, gain, offset); }

}  // namespace analogies

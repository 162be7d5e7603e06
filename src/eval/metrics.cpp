#include "eval/metrics.hpp"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "engine/color.hpp"

namespace analogies {

double psnrLuma(const cv::Mat& a, const cv::Mat& b) {
    CV_Assert(a.size() == b.size());
    cv::Mat diff;
    cv::absdiff(luminance(a), luminance(b), diff);
    const double mse = cv::mean(diff.mul(diff))[0];
    return mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
}

double zncc(const cv::Mat& x_in, const cv::Mat& y_in) {
    CV_Assert(x_in.size() == y_in.size() && x_in.type() == CV_32F && y_in.type() == CV_32F);
    const cv::Mat x = x_in - cv::mean(x_in)[0], y = y_in - cv::mean(y_in)[0];
    const double denom = std::sqrt(x.dot(x) * y.dot(y));
    return denom > 0 ? x.dot(y) / denom : 0.0;
}

double znccLuma(const cv::Mat& a, const cv::Mat& b) { return zncc(luminance(a), luminance(b)); }

double ssimLuma(const cv::Mat& a, const cv::Mat& b) {
    CV_Assert(a.size() == b.size());
    const double c1 = 6.5025, c2 = 58.5225;  // (0.01 * 255)^2, (0.03 * 255)^2
    const cv::Mat x = luminance(a), y = luminance(b);
    auto blur = [](const cv::Mat& m) {
        cv::Mat out;
        cv::GaussianBlur(m, out, cv::Size(11, 11), 1.5);
        return out;
    };
    const cv::Mat mx = blur(x), my = blur(y);
    const cv::Mat sxx = blur(x.mul(x)) - mx.mul(mx), syy = blur(y.mul(y)) - my.mul(my), sxy = blur(x.mul(y)) - mx.mul(my);
    cv::Mat num = (2 * mx.mul(my) + c1).mul(2 * sxy + c2);
    cv::Mat den = (mx.mul(mx) + my.mul(my) + c1).mul(sxx + syy + c2);
    cv::Mat ssim;
    cv::divide(num, den, ssim);
    return cv::mean(ssim)[0];
}

}  // namespace analogies

namespace analogies {

EndpointError endpointError(const cv::Mat& estimate, const cv::Mat& truth, const cv::Mat& mask) {
    CV_Assert(estimate.type() == CV_32FC2 && truth.type() == CV_32FC2 && estimate.size() == truth.size());
    double sum = 0.0;
    long count = 0;
    for (int y = 0; y < truth.rows; ++y)
        for (int x = 0; x < truth.cols; ++x) {
            const cv::Vec2f t = truth.at<cv::Vec2f>(y, x), e = estimate.at<cv::Vec2f>(y, x);
            if (std::abs(t[0]) > 1e9f || std::abs(t[1]) > 1e9f) continue;
            if (!mask.empty() && !mask.at<uchar>(y, x)) continue;
            sum += std::hypot(e[0] - t[0], e[1] - t[1]);
            ++count;
        }
    return {count ? sum / count : 0.0, count};
}

}  // namespace analogies

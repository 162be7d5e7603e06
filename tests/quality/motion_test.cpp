// Motion estimation against a ground truth made here (issue 3): a real photo is frame 1, and frame 0
// is it warped by a known smooth flow, so that frame 0's flow is known at every pixel. Endpoint
// error at most 0.6x the zero-flow error on each pair; the error of the truth rounded to whole
// pixels, the floor of a motion in whole pixels as the product's is, is printed beside it. The
// Middlebury figures it replaces, measured on the developers' copy, are in docs/DEPARTURES.md ("Motion").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>
#include <opencv2/imgproc.hpp>

#include "engine/motion.hpp"
#include "engine/style_model.hpp"
#include "engine/temporal_synthesizer.hpp"
#include "eval/metrics.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

struct WarpCase {
    const char* name;
    const char* photo;          // under tests/data/debian
    cv::Size size;              // the photo centre-cropped and scaled to it (its own, or Yosemite's)
    double random_px;           // the largest displacement of the smooth random part
    double rotation_deg, zoom;  // about the centre
    int seed;
};

void PrintTo(const WarpCase& c, std::ostream* os) { *os << c.name; }

// Frame 0's flow f (I0(x) = I1(x + f(x))): Gaussian noise on a 5x4 grid, upscaled bicubically and
// scaled so that its largest |f| is random_px, plus a rotation and a zoom about the centre.
cv::Mat knownFlow(cv::Size size, const WarpCase& c) {
    cv::Mat coarse(4, 5, CV_32FC2), flow;
    cv::RNG rng(c.seed);
    rng.fill(coarse, cv::RNG::NORMAL, 0.0, 1.0);
    cv::resize(coarse, flow, size, 0, 0, cv::INTER_CUBIC);
    std::vector<cv::Mat> uv;
    cv::split(flow, uv);
    cv::Mat magnitude;
    cv::magnitude(uv[0], uv[1], magnitude);
    double largest = 0.0;
    cv::minMaxLoc(magnitude, nullptr, &largest);
    flow *= c.random_px / largest;
    const double angle = c.rotation_deg * CV_PI / 180.0, cx = (size.width - 1) / 2.0, cy = (size.height - 1) / 2.0;
    const double a = c.zoom * std::cos(angle) - 1.0, b = c.zoom * std::sin(angle);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            flow.at<cv::Vec2f>(y, x) += cv::Vec2f(static_cast<float>(a * (x - cx) - b * (y - cy)),
                                                  static_cast<float>(b * (x - cx) + a * (y - cy)));
    return flow;
}

class MotionAccuracy : public ::testing::TestWithParam<WarpCase> {};

TEST_P(MotionAccuracy, EndpointErrorIsAtMostSixTenthsOfZeroFlow) {
    const WarpCase& c = GetParam();
    cv::Mat f1;
    cv::cvtColor(test::loadPhoto(c.photo, c.size), f1, cv::COLOR_BGR2GRAY);
    const cv::Mat truth = knownFlow(f1.size(), c);
    cv::Mat map(truth.size(), CV_32FC2), f0;
    cv::Mat mask(truth.size(), CV_8U, cv::Scalar(255));  // where x + f(x) lies inside frame 1
    for (int y = 0; y < truth.rows; ++y)
        for (int x = 0; x < truth.cols; ++x) {
            const cv::Vec2f to = cv::Vec2f(static_cast<float>(x), static_cast<float>(y)) + truth.at<cv::Vec2f>(y, x);
            map.at<cv::Vec2f>(y, x) = to;
            if (to[0] < 0 || to[1] < 0 || to[0] > f1.cols - 1 || to[1] > f1.rows - 1) mask.at<uchar>(y, x) = 0;
        }
    cv::remap(f1, f0, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);

    const EndpointError zero = endpointError(cv::Mat::zeros(truth.size(), CV_32FC2), truth, mask);
    cv::Mat rounded;
    truth.convertTo(rounded, CV_16SC2);
    rounded.convertTo(rounded, CV_32FC2);
    const EndpointError whole = endpointError(rounded, truth, mask);
    std::printf("%-21s zero flow %.3f px, truth in whole pixels %.3f px (%ld pixels)\n", c.name, zero.mean, whole.mean,
                zero.pixels);
    // Each search over the pyramid the synthesizer makes of frames this size.
    for (MotionSearch search : {MotionSearch::Full, MotionSearch::CoarseToFine}) {
        // prev(p) of frame 0 in frame 1 is the forward flow of frame 0.
        MotionEstimator estimator(5, TemporalParams().motion_smoothness, search);
        const MotionField& motion = estimator.estimatePyramid(f0, f1, levelsFor(f0.size(), AnalogyParams()));
        cv::Mat estimate;
        motion.displacement.convertTo(estimate, CV_32FC2);
        const EndpointError ours = endpointError(estimate, truth, mask);
        const char* name = search == MotionSearch::Full ? "full" : "coarse-to-fine";
        std::printf("%-21s %-14s EPE %.3f px, ratio %.2f\n", c.name, name, ours.mean, ours.mean / zero.mean);
        EXPECT_LE(ours.mean, 0.6 * zero.mean) << name;
    }
}

// The displacements of Middlebury's RubberWhale (at most 4.6 px): a smooth random field of at most
// 3 px; a rotation of 0.5 degrees and a zoom of 1 % (4.6 px in the corners); both, on a second photo
// at about the size of Yosemite's frames.
INSTANTIATE_TEST_SUITE_P(
    KnownWarp, MotionAccuracy,
    ::testing::Values(WarpCase{"RubberWhaleRandom", "stills/rubberwhale1.png", {584, 388}, 3.0, 0.0, 1.0, 1},
                      WarpCase{"RubberWhaleRotateZoom", "stills/rubberwhale1.png", {584, 388}, 0.0, 0.5, 1.01, 2},
                      WarpCase{"HomeRandomRotateZoom", "stills/home.jpg", {320, 240}, 2.0, -0.5, 0.99, 3}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace analogies

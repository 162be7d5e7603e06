// Motion estimation against Middlebury ground truth (issue 3): endpoint error at most 0.6x the
// zero-flow error on each pair.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/motion.hpp"
#include "engine/style_model.hpp"
#include "engine/temporal_synthesizer.hpp"
#include "eval/metrics.hpp"
#include "io/flow_io.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

struct FlowCase {
    const char* name;
    const char* frame0;
    const char* frame1;
    const char* flow;
    bool mask_sky;
};

void PrintTo(const FlowCase& c, std::ostream* os) { *os << c.name; }

class MotionAccuracy : public ::testing::TestWithParam<FlowCase> {};

TEST_P(MotionAccuracy, EndpointErrorIsAtMostSixTenthsOfZeroFlow) {
    REQUIRE_SHARED_DATA();
    const FlowCase& c = GetParam();
    const cv::Mat f0 = cv::imread(test::dataPath(c.frame0), cv::IMREAD_GRAYSCALE);
    const cv::Mat f1 = cv::imread(test::dataPath(c.frame1), cv::IMREAD_GRAYSCALE);
    const cv::Mat truth = readFlo(test::dataPath(c.flow));
    ASSERT_EQ(f0.size(), truth.size());
    cv::Mat mask(truth.size(), CV_8U, cv::Scalar(255));
    if (c.mask_sky)  // Yosemite's sky has the constant ground truth (1, 0)
        for (int y = 0; y < truth.rows; ++y)
            for (int x = 0; x < truth.cols; ++x)
                if (truth.at<cv::Vec2f>(y, x) == cv::Vec2f(1.0f, 0.0f)) mask.at<uchar>(y, x) = 0;
    const EndpointError zero = endpointError(cv::Mat::zeros(truth.size(), CV_32FC2), truth, mask);
    // Each search over the pyramid the synthesizer makes of frames this size.
    for (MotionSearch search : {MotionSearch::Full, MotionSearch::CoarseToFine}) {
        // prev(p) of frame 0 in frame 1 is the forward flow of frame 0.
        MotionEstimator estimator(5, TemporalParams().motion_smoothness, search);
        const MotionField& motion = estimator.estimatePyramid(f0, f1, levelsFor(f0.size(), AnalogyParams()));
        cv::Mat estimate;
        motion.displacement.convertTo(estimate, CV_32FC2);
        const EndpointError ours = endpointError(estimate, truth, mask);
        const char* name = search == MotionSearch::Full ? "full" : "coarse-to-fine";
        std::printf("%-12s %-14s EPE %.3f px, zero flow %.3f px, ratio %.2f (%ld pixels)\n", c.name, name, ours.mean,
                    zero.mean, ours.mean / zero.mean, ours.pixels);
        EXPECT_LE(ours.mean, 0.6 * zero.mean) << name;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Middlebury, MotionAccuracy,
    ::testing::Values(FlowCase{"RubberWhale", "flow/middlebury/RubberWhale/frame10.png",
                               "flow/middlebury/RubberWhale/frame11.png", "flow/middlebury/RubberWhale/flow10.flo", false},
                      FlowCase{"Dimetrodon", "flow/middlebury/Dimetrodon/frame10.png",
                               "flow/middlebury/Dimetrodon/frame11.png", "flow/middlebury/Dimetrodon/flow10.flo", false},
                      FlowCase{"Yosemite", "flow/yosemite/yos9.png", "flow/yosemite/yos10.png",
                               "flow/yosemite/correct_yos.flo", true}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace analogies

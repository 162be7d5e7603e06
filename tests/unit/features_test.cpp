#include <gtest/gtest.h>

#include <numeric>
#include <set>

#include "engine/features.hpp"

namespace analogies {
namespace {

TEST(Features, CausalShapeIsTheTwelvePixelsBeforeTheCentreInScanOrder) {
    std::set<std::pair<int, int>> causal;
    for (const Offset& o : kCausalOffsets) causal.insert({o.dy, o.dx});
    EXPECT_EQ(causal.size(), 12u);
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const bool before_centre = dy < 0 || (dy == 0 && dx < 0);
            EXPECT_EQ(causal.count({dy, dx}) == 1, before_centre) << dx << "," << dy;
        }
}

TEST(Features, DimensionsAre37AtTheCoarsestAnd55Elsewhere) {
    EXPECT_EQ(FeatureLayout(false).dims(), 37);
    EXPECT_EQ(FeatureLayout(true).dims(), 55);
}

cv::Mat ramp(int w, int h) {
    cv::Mat m(h, w, CV_32F);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) m.at<float>(y, x) = static_cast<float>(x + 100 * y);
    return m;
}

TEST(Features, FoldedWeightsMakeSquaredDistanceTheGaussianWeightedSum) {
    // Two constant planes one unit apart: the squared distance equals the sum of the weights,
    // which is 1 for the full 5x5 block, and 1 for each 3x3 coarse block.
    LevelPlanes a{cv::Mat(9, 9, CV_32F, cv::Scalar(0)), cv::Mat(9, 9, CV_32F, cv::Scalar(0)),
                  cv::Mat(5, 5, CV_32F, cv::Scalar(0)), cv::Mat(5, 5, CV_32F, cv::Scalar(0))};
    LevelPlanes b{cv::Mat(9, 9, CV_32F, cv::Scalar(1)), a.filtered, a.coarse_unfiltered, cv::Mat(5, 5, CV_32F, cv::Scalar(1))};
    const FeatureLayout layout(true);
    std::vector<float> fa(55), fb(55);
    layout.gather(a, 4, 4, fa.data());
    layout.gather(b, 4, 4, fb.data());
    EXPECT_NEAR(squaredDistance(fa.data(), fb.data(), 55), 2.0f, 1e-5);
}

TEST(Features, OutsidePixelsReadClampToEdge) {
    const FeatureLayout layout(false);
    const LevelPlanes planes{ramp(6, 4), ramp(6, 4), {}, {}};
    std::vector<float> corner(37), inside(37);
    layout.gather(planes, 0, 0, corner.data());
    // Unweighted, the corner's 5x5 reads rows {0,0,0,1,2} and columns {0,0,0,1,2}.
    std::vector<float> ones(37);
    const LevelPlanes unit{cv::Mat(4, 6, CV_32F, cv::Scalar(1)), cv::Mat(4, 6, CV_32F, cv::Scalar(1)), {}, {}};
    layout.gather(unit, 0, 0, ones.data());
    const int rows[5] = {0, 0, 0, 1, 2}, cols[5] = {0, 0, 0, 1, 2};
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i)
            EXPECT_FLOAT_EQ(corner[j * 5 + i] / ones[j * 5 + i], static_cast<float>(cols[i] + 100 * rows[j]));
}

TEST(Features, CoarseBlocksReadAroundTheParentPixel) {
    const FeatureLayout layout(true);
    const LevelPlanes unit{cv::Mat(10, 10, CV_32F, cv::Scalar(1)), cv::Mat(10, 10, CV_32F, cv::Scalar(1)),
                           cv::Mat(5, 5, CV_32F, cv::Scalar(1)), cv::Mat(5, 5, CV_32F, cv::Scalar(1))};
    const LevelPlanes planes{unit.unfiltered, unit.filtered, ramp(5, 5), ramp(5, 5)};
    std::vector<float> w(55), f(55);
    layout.gather(unit, 5, 7, w.data());
    layout.gather(planes, 5, 7, f.data());
    // Parent of (5, 7) is (2, 3); the centre of each coarse block is element 4 of its 9.
    EXPECT_FLOAT_EQ(f[37 + 4] / w[37 + 4], 2.0f + 300.0f);
    EXPECT_FLOAT_EQ(f[46 + 4] / w[46 + 4], 2.0f + 300.0f);
    EXPECT_FLOAT_EQ(f[37 + 0] / w[37 + 0], 1.0f + 200.0f);
}

}  // namespace
}  // namespace analogies

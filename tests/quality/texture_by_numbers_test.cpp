// Texture-by-numbers (issue 2): B' copies from A pixels that carry B's label.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "engine/image_analogy.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

// The label maps use three pure colours (blue sky, green rock, red sea), the sky as a gradient
// of blue: a pixel's label is its strongest channel, and -1 where a second channel reaches a
// quarter of it (an anti-aliased edge mixes two labels).
int labelOf(const cv::Vec3b& bgr) {
    const int strongest = static_cast<int>(std::max_element(bgr.val, bgr.val + 3) - bgr.val);
    for (int c = 0; c < 3; ++c)
        if (c != strongest && 4 * bgr[c] >= bgr[strongest]) return -1;
    return strongest;
}

// Unambiguous: the pixel and its whole 3x3 neighbourhood carry one label.
int unambiguousLabel(const cv::Mat& labels, int x, int y) {
    const int label = labelOf(labels.at<cv::Vec3b>(y, x));
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int xx = std::clamp(x + dx, 0, labels.cols - 1), yy = std::clamp(y + dy, 0, labels.rows - 1);
            if (labelOf(labels.at<cv::Vec3b>(yy, xx)) != label) return -1;
        }
    return label;
}

TEST(TextureByNumbers, CopiedPixelsCarryTheTargetsLabel) {
    REQUIRE_SHARED_DATA();
    const cv::Mat a = cv::imread(test::dataPath("styles/texbynum/source_segment.png"), cv::IMREAD_COLOR);
    const cv::Mat ap = cv::imread(test::dataPath("styles/texbynum/source_photo.png"), cv::IMREAD_COLOR);
    const cv::Mat b = cv::imread(test::dataPath("styles/texbynum/target_segment.png"), cv::IMREAD_COLOR);
    AnalogyParams params;
    params.remap_luminance = false;  // label colours are identities, not tones to be matched
    const AnalogyResult result = synthesizeImage(a, ap, b, params);
    ASSERT_EQ(result.output.size(), b.size());
    ASSERT_EQ(a.size(), workingSizeFor(a.size(), b.size(), params.example_scale)) << "A must be used unscaled here";

    long counted = 0, agreeing = 0;
    for (int y = 0; y < b.rows; ++y)
        for (int x = 0; x < b.cols; ++x) {
            const int label = unambiguousLabel(b, x, y);
            if (label < 0) continue;
            const cv::Vec2i s = result.source_map.at<cv::Vec2i>(y, x);
            ++counted;
            agreeing += labelOf(a.at<cv::Vec3b>(s[1], s[0])) == label;
        }
    const double share = static_cast<double>(agreeing) / counted;
    std::printf("texture-by-numbers: %.2f %% of %ld unambiguous pixels copied from their own label (kappa %.1f)\n",
                100.0 * share, counted, params.kappa);
    EXPECT_GE(share, 0.90);
}

}  // namespace
}  // namespace analogies

// Texture-by-numbers (issue 2): B' copies from A pixels that carry B's label. A is the label map
// `analogies labels` draws of a photo (4 classes), A' the photo; B is the label map of other
// footage: the first frame of tests/data/labels_vtest.mkv (vtest.avi through `analogies labels`).
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/image_analogy.hpp"
#include "engine/label_map.hpp"
#include "engine/style_model.hpp"
#include "eval/style_quality.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

TEST(TextureByNumbers, CopiedPixelsCarryTheTargetsLabel) {
    constexpr int kClasses = 4;  // labels_vtest.mkv's
    const cv::Mat ap = test::loadPhoto("stills/fruits.jpg", {320, 240});
    const cv::Mat a = labelMap(ap, fitLabelClasses(ap, kClasses));
    const cv::Mat b = test::decodeVideo(ANALOGIES_SOURCE_DIR "/tests/data/labels_vtest.mkv").front();
    AnalogyParams params;
    params.remap_luminance = false;  // label greys are identities, not tones to be matched
    const AnalogyResult result = synthesizeImage(a, ap, b, params);
    ASSERT_EQ(result.output.size(), b.size());
    ASSERT_EQ(a.size(), workingSizeFor(a.size(), b.size(), params.example_scale)) << "A must be used unscaled here";

    const double share = ownLabelShare(b, a, result.source_map, LabelClasses::readingGreys(kClasses));
    std::printf("texture-by-numbers: %.2f %% of the unambiguous pixels copied from their own label (kappa %.1f)\n",
                100.0 * share, params.kappa);
    EXPECT_GE(share, 0.90);
}

}  // namespace
}  // namespace analogies

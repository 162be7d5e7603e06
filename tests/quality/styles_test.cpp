// Every bundled style on real footage it was not tuned on (vtest.avi, static camera, and
// realshort.mp4, handheld; the styles were tuned on box.mp4), at 320x240, temporal output: the
// scene kept, the style taken, no flicker (the styles issue's bars, StyleBars). Texture by
// numbers on a label clip of real footage: pixels keep their label.
#include <gtest/gtest.h>

#include <cstdio>

#include "eval/style_quality.hpp"
#include "io/image_io.hpp"
#include "style/style_folder.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

constexpr int kFrames = 30;

// temporal_figures: also flicker and warping error against --independent (the static camera's bars).
StyleQuality measure(const StyleFolder& style, const std::vector<cv::Mat>& frames,
                     const std::optional<LabelClasses>& labels = {}, bool temporal_figures = true) {
    TemporalParams params;
    applyStyleSettings(style.settings, params);
    const StyleQuality q = evaluateStyle(frames, readImage(style.aPath()), readImage(style.aPrimePath()), params,
                                         labels, temporal_figures);
    std::printf("%-20s content %.3f contrast %.3f texture %.3f", style.name.c_str(), q.content, q.contrast,
                q.textureRatio());
    if (temporal_figures)
        std::printf(" flicker x%.3f warp x%.3f  %.0f ms/frame", q.flicker_ratio, q.warp_ratio, q.median_frame_ms);
    if (q.own_labels) std::printf(" own labels %.5f", *q.own_labels);
    std::printf("\n");
    return q;
}

TEST(BundledStyles, AtLeastSixPainterlyStylesAndTextureByNumbers) {
    EXPECT_GE(test::painterlyStyles().size(), 7u);
    EXPECT_TRUE(openStyleFolder(std::string(ANALOGIES_STYLES_DIR) + "/texture-by-numbers").settings.value("labels"));
}

// A test per style, so that each fits ctest's time limit and two run at once.
class EveryStyle : public testing::TestWithParam<std::string> {
protected:
    const StyleFolder style = openStyleFolder(std::string(ANALOGIES_STYLES_DIR) + "/" + GetParam());
};

TEST_P(EveryStyle, KeepsTheSceneAndTakesTheStyleOnAStaticCamera) {
    const StyleQuality q = measure(style, test::loadClip("video/vtest.avi", kFrames, test::kQualitySize));
    EXPECT_GE(q.content, StyleBars::kContentMin);
    EXPECT_GE(q.contrast, StyleBars::kContrastMin);
    EXPECT_LE(q.textureRatio(), StyleBars::kTextureMax);
    EXPECT_LE(q.flicker_ratio, StyleBars::kFlickerMax);
    EXPECT_LE(q.warp_ratio, StyleBars::kWarpMax);
}

TEST_P(EveryStyle, KeepsTheSceneAndTakesTheStyleHandheld) {
    // The temporal bars are a static camera's.
    const StyleQuality q =
        measure(style, test::loadClip("video/realshort.mp4", kFrames, test::kQualitySize), {}, false);
    EXPECT_GE(q.content, StyleBars::kContentMin);
    EXPECT_GE(q.contrast, StyleBars::kContrastMin);
    EXPECT_LE(q.textureRatio(), StyleBars::kTextureMax);
}

INSTANTIATE_TEST_SUITE_P(BundledStyles, EveryStyle, testing::ValuesIn(test::painterlyStyleNames()),
                         test::styleTestName);

// tests/data/labels_vtest.mkv: vtest.avi's frames 0-29 at 320x240 through
// `analogies labels --classes 4` (the clip is ours; the footage is OpenCV's, Apache-2.0).
TEST(BundledStyles, TextureByNumbersKeepsEveryRegionsLabel) {
    const StyleFolder style = openStyleFolder(std::string(ANALOGIES_STYLES_DIR) + "/texture-by-numbers");
    const std::vector<cv::Mat> frames = test::decodeVideo(ANALOGIES_SOURCE_DIR "/tests/data/labels_vtest.mkv");
    ASSERT_EQ(frames.size(), 30u);
    const StyleQuality q =
        measure(style, frames, LabelClasses::readingGreys(static_cast<int>(*style.settings.value("labels"))));
    EXPECT_GE(*q.own_labels, StyleBars::kLabelsMin);
    EXPECT_LE(q.flicker_ratio, StyleBars::kFlickerMax);
}

}  // namespace
}  // namespace analogies

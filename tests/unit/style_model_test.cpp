#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "engine/style_model.hpp"
#include "eval/known_filters.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

cv::Mat colourTexture(cv::Size size, int seed) {
    cv::Mat bgr;
    cv::cvtColor(test::randomTexture(size, seed), bgr, cv::COLOR_GRAY2BGR);
    return bgr;
}

// Whether every level coarser than the finest has an index over all its source vectors.
bool coarseLevelsReady(const StyleModel& model) {
    for (int i = 0; i + 1 < model.levels(); ++i) {
        const SourceLevel& level = model.level(i);
        const int pixels = level.width() * level.height();
        if (!level.index || level.index->size() != pixels) return false;
    }
    return true;
}

TEST(StyleModel, CoarseWorkRunsOnceWithEveryCoarserLevelReady) {
    const cv::Mat a = colourTexture({320, 240}, 7);
    int calls = 0, levels_seen = 0;
    bool ready = false;
    const StyleModel model(a, gaussianBlur(a), a.size(), LumaStats{120.0, 50.0}, AnalogyParams{},
                           [&](const StyleModel& coarse) {
                               ++calls;
                               levels_seen = coarse.levels();
                               ready = coarseLevelsReady(coarse);
                           });
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(levels_seen, 4);
    EXPECT_TRUE(ready);
    EXPECT_EQ(model.finest().index->size(), a.cols * a.rows);
}

TEST(StyleModel, OneLevelHasNoCoarseWork) {
    const cv::Mat a = colourTexture({160, 120}, 8);
    AnalogyParams params;
    params.levels = 1;
    int calls = 0;
    const StyleModel model(a, gaussianBlur(a), a.size(), LumaStats{120.0, 50.0}, params,
                           [&](const StyleModel&) { ++calls; });
    EXPECT_EQ(model.levels(), 1);
    EXPECT_EQ(calls, 0);
}

TEST(StyleModel, ATargetTooSmallForItsLevelsIsNamed) {
    AnalogyParams params;
    params.levels = 5;
    try {
        levelsFor({40, 30}, params);
        FAIL() << "no error for 5 levels of a 40x30 target";
    } catch (const InputError& e) {
        EXPECT_EQ(e.subject, InputError::Subject::Target);
        EXPECT_NE(std::string(e.what()).find("40x30"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace analogies

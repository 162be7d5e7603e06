// The structure issue's bar: people stay recognisable in B'. Photos of people that the styles
// were not made from (tests/data/faces, NOTICE.md there), 320 px on the long side, through every
// painterly bundled style: the faces OpenCV's frontal-face cascade finds in B must mostly be
// found again in B' (StructureBars::kFacesKeptMin). The product has no face detector; the
// cascade only checks its result.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "engine/image_analogy.hpp"
#include "engine/settings.hpp"
#include "eval/structure_quality.hpp"
#include "io/image_io.hpp"
#include "style/style_folder.hpp"
#include "style/style_settings.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

std::vector<cv::Mat> facePhotos() {
    std::vector<std::string> paths;
    for (const auto& entry : std::filesystem::directory_iterator(ANALOGIES_SOURCE_DIR "/tests/data/faces"))
        if (entry.path().extension() == ".png") paths.push_back(entry.path().string());
    std::sort(paths.begin(), paths.end());
    std::vector<cv::Mat> photos;
    for (const std::string& p : paths) photos.push_back(readImage(p));
    return photos;
}

FaceFigures facesKept(const StyleFolder& style, const std::vector<cv::Mat>& photos, StructureMode structure) {
    TemporalParams params;
    applyStyleSettings(style.settings, params);
    params.analogy.structure = structure;
    FaceDetector detector(kDefaultFaceCascade);
    const cv::Mat a = readImage(style.aPath()), a_prime = readImage(style.aPrimePath());
    FaceFigures all;
    for (const cv::Mat& b : photos)
        all += measureFaces(detector, b, synthesizeImage(a, a_prime, b, params.analogy).output);
    return all;
}

// Where a style carries structure (style.ini: structure = on or flat), its faces meet the bar as
// it ships; in every style, carrying structure keeps at least as many faces as the paper's method.
// A test per style, so that each fits ctest's time limit and two run at once.
class StyledFaces : public testing::TestWithParam<std::string> {};

TEST_P(StyledFaces, PainterlyStylesKeepThePeoplesFaces) {
    ASSERT_TRUE(std::filesystem::exists(kDefaultFaceCascade))
        << "no face cascade: scripts/setup.sh installs opencv-data";
    const std::vector<cv::Mat> photos = facePhotos();
    ASSERT_GE(photos.size(), 4u);
    const StyleFolder style = openStyleFolder(std::string(ANALOGIES_STYLES_DIR) + "/" + GetParam());
    const double shipped = style.settings.value("structure").value_or(0);
    const auto carrying = shipped != 0 ? static_cast<StructureMode>(static_cast<int>(shipped)) : StructureMode::On;
    const FaceFigures plain = facesKept(style, photos, StructureMode::Off);
    const FaceFigures carried = facesKept(style, photos, carrying);
    std::printf("%-14s faces kept: paper's method %d/%d, structure %s %d/%d (ships with structure %s)\n",
                style.name.c_str(), plain.kept, plain.found,
                setting("structure").format(static_cast<int>(carrying)).c_str(), carried.kept, carried.found,
                setting("structure").format(shipped).c_str());
    ASSERT_GE(carried.found, 5);
    EXPECT_GE(carried.kept, plain.kept);
    if (shipped != 0) {
        EXPECT_GE(*carried.keptShare(), StructureBars::kFacesKeptMin);
    }
}

INSTANTIATE_TEST_SUITE_P(EveryPainterlyStyle, StyledFaces, testing::ValuesIn(test::painterlyStyleNames()),
                         test::styleTestName);

}  // namespace
}  // namespace analogies

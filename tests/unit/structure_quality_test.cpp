// The structure measures themselves (eval/structure_quality.hpp): they must be able to say no.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "eval/structure_quality.hpp"
#include "io/image_io.hpp"

namespace analogies {
namespace {

const std::string kAstronaut = ANALOGIES_SOURCE_DIR "/tests/data/faces/astronaut.png";

FaceDetector cascade() {
    if (!std::filesystem::exists(kDefaultFaceCascade))
        ADD_FAILURE() << "no face cascade at " << kDefaultFaceCascade << ": scripts/setup.sh installs opencv-data";
    return FaceDetector(kDefaultFaceCascade);
}

TEST(FineStructure, IsOneForTheImageItselfAndLowOnceItsDetailIsBlurredAway) {
    const cv::Mat b = readImage(kAstronaut);
    EXPECT_NEAR(fineStructure(b, b), 1.0, 1e-6);
    cv::Mat blurred;
    cv::GaussianBlur(b, blurred, cv::Size(), 3.0);
    EXPECT_LT(fineStructure(b, blurred), 0.5);
    EXPECT_EQ(fineStructure(b, cv::Mat(b.size(), CV_8UC3, cv::Scalar::all(128))), 0.0);
}

TEST(Faces, AFaceIsKeptByItselfAndLostInAFlatImage) {
    FaceDetector detector = cascade();
    const cv::Mat b = readImage(kAstronaut);
    const FaceFigures same = measureFaces(detector, b, b);
    ASSERT_EQ(same.found, 1);
    EXPECT_EQ(same.kept, 1);
    EXPECT_NEAR(*same.fineZncc(), 1.0, 1e-6);

    const FaceFigures flat = measureFaces(detector, b, cv::Mat(b.size(), CV_8UC3, cv::Scalar::all(128)));
    EXPECT_EQ(flat.found, 1);
    EXPECT_EQ(flat.kept, 0);
    EXPECT_EQ(*flat.keptShare(), 0.0);
}

TEST(Faces, AFaceMovedAwayIsNotKept) {
    FaceDetector detector = cascade();
    const cv::Mat b = readImage(kAstronaut);
    cv::Mat moved;
    cv::warpAffine(b, moved, cv::Matx23d(1, 0, 120, 0, 1, 120), b.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    const FaceFigures f = measureFaces(detector, b, moved);
    EXPECT_EQ(f.found, 1);
    EXPECT_EQ(f.kept, 0);
}

TEST(Faces, NoFaceIsNothingToMeasureNotAScoreOfZero) {
    FaceDetector detector = cascade();
    const cv::Mat flat(240, 320, CV_8UC3, cv::Scalar(90, 120, 150));
    const FaceFigures f = measureFaces(detector, flat, flat);
    EXPECT_EQ(f.found, 0);
    EXPECT_FALSE(f.keptShare());
    EXPECT_FALSE(f.fineZncc());
}

TEST(Faces, ACascadeThatCannotBeReadIsNamed) {
    try {
        FaceDetector detector(kAstronaut);
        FAIL() << "a PNG was taken for a cascade";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(kAstronaut), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace analogies

// Label maps for texture by numbers: classes of equal area, drawn as evenly spaced greys.
#include <gtest/gtest.h>

#include <set>

#include "engine/label_map.hpp"

namespace analogies {
namespace {

cv::Mat horizontalRamp(cv::Size size) {
    cv::Mat grey(size, CV_8U);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) grey.at<uchar>(y, x) = static_cast<uchar>(x * 255 / (size.width - 1));
    cv::Mat bgr;
    cv::merge(std::vector<cv::Mat>{grey, grey, grey}, bgr);
    return bgr;
}

TEST(LabelMap, ClassesSplitARampIntoEqualBands) {
    const cv::Mat ramp = horizontalRamp({400, 40});
    const LabelClasses classes = fitLabelClasses(ramp, 4);
    ASSERT_EQ(classes.count(), 4);
    const cv::Mat labels = labelMap(ramp, classes);
    std::vector<int> area(4, 0);
    for (int x = 0; x < labels.cols; ++x) ++area[classes.classOfGrey(labels.at<cv::Vec3b>(20, x)[0])];
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(area[k], 100, 6) << "class " << k;
    // Darker classes lie to the left.
    EXPECT_EQ(classes.classOfGrey(labels.at<cv::Vec3b>(20, 10)[0]), 0);
    EXPECT_EQ(classes.classOfGrey(labels.at<cv::Vec3b>(20, 390)[0]), 3);
}

TEST(LabelMap, DrawsOnlyTheClassGreys) {
    cv::Mat noise(60, 80, CV_8UC3);
    cv::randu(noise, 0, 256);
    const LabelClasses classes = fitLabelClasses(noise, 3);
    const cv::Mat labels = labelMap(noise, classes);
    std::set<int> greys;
    for (auto it = labels.begin<cv::Vec3b>(); it != labels.end<cv::Vec3b>(); ++it) {
        EXPECT_EQ((*it)[0], (*it)[1]);
        greys.insert((*it)[0]);
    }
    for (int g : greys) EXPECT_TRUE(g == 0 || g == 127 || g == 255) << g;
    EXPECT_EQ(classes.grey(0), 0);
    EXPECT_EQ(classes.grey(2), 255);
    EXPECT_EQ(classes.classOfGrey(120), 1);
}

// Footage is made into label maps with the classes of its shot's first frame; a label map passes.
TEST(LabelInput, FitsOnAShotsFirstFrameKeepsThoseClassesAndPassesALabelMap) {
    const cv::Mat ramp = horizontalRamp({400, 40});
    cv::Mat darker;
    ramp.convertTo(darker, -1, 0.5);
    LabelInput input(4);
    const cv::Mat first = input.labelled(ramp);
    EXPECT_TRUE(input.made());
    EXPECT_EQ(cv::norm(first, labelMap(ramp, fitLabelClasses(ramp, 4)), cv::NORM_INF), 0.0);
    // The darker frame keeps the first frame's classes: its right half is not the top class.
    const cv::Mat kept = input.labelled(darker);
    EXPECT_EQ(cv::norm(kept, labelMap(darker, fitLabelClasses(ramp, 4)), cv::NORM_INF), 0.0);
    EXPECT_LT(kept.at<cv::Vec3b>(20, 390)[0], 255);
    // A new shot fits again.
    input.newShot();
    EXPECT_EQ(cv::norm(input.labelled(darker), labelMap(darker, fitLabelClasses(darker, 4)), cv::NORM_INF), 0.0);
    // A label map is read as it is.
    LabelInput reading(4);
    EXPECT_EQ(cv::norm(reading.labelled(first), first, cv::NORM_INF), 0.0);
    EXPECT_FALSE(reading.made());
}

}  // namespace
}  // namespace analogies

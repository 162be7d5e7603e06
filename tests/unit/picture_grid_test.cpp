// The pictures made to be looked at: grids of captioned frames and the search modes' colours.
#include <gtest/gtest.h>

#include "io/mode_map.hpp"
#include "io/picture_grid.hpp"

namespace analogies {
namespace {

cv::Mat plain(cv::Scalar bgr) { return cv::Mat(30, 40, CV_8UC3, bgr); }

TEST(PictureGrid, ColumnsSitSideBySideUnderTheirCaptionsAndRowsAreCaptionedOnTheFirstColumn) {
    const cv::Scalar red(0, 0, 200), blue(200, 0, 0), green(0, 200, 0), grey(90, 90, 90);
    const cv::Mat grid = pictureGrid({{"input", {plain(red), plain(blue)}}, {"oil", {plain(green), plain(grey)}}},
                                     {"frame 0", "frame 9"});
    const int band = grid.rows - 60;
    ASSERT_EQ(grid.cols, 80);
    ASSERT_GT(band, 10);  // room for a caption
    // Each picture in its cell; the second column's pictures untouched, the first's captioned.
    EXPECT_EQ(cv::norm(grid(cv::Rect(40, band, 40, 30)), plain(green), cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(grid(cv::Rect(40, band + 30, 40, 30)), plain(grey), cv::NORM_INF), 0.0);
    EXPECT_GT(cv::norm(grid(cv::Rect(0, band, 40, 30)), plain(red), cv::NORM_INF), 0.0);
    EXPECT_EQ(grid.at<cv::Vec3b>(band + 29, 39), cv::Vec3b(0, 0, 200));  // the caption's corner spares the rest
    EXPECT_EQ(grid.at<cv::Vec3b>(band + 59, 39), cv::Vec3b(200, 0, 0));
    // The caption band: white, with dark text over the first column's caption.
    double darkest = 255.0;
    cv::minMaxLoc(grid(cv::Rect(0, 0, 40, band)).reshape(1), &darkest);
    EXPECT_LT(darkest, 100.0);
}

TEST(ContactSheet, KeepsEveryNthFrameUpToItsRowsInputBesideOutput) {
    ContactSheet sheet(2, 3);
    EXPECT_TRUE(sheet.image().empty());
    for (int frame = 0; frame < 10; ++frame)
        sheet.offer(frame, plain(cv::Scalar(frame * 20.0)), plain(cv::Scalar(0, frame * 20.0)));
    const cv::Mat image = sheet.image();
    ASSERT_EQ(image.cols, 80);
    const int band = image.rows - 60;
    // Frames 0 and 3: the outputs, uncaptioned, in the second column.
    EXPECT_EQ(cv::norm(image(cv::Rect(40, band, 40, 30)), plain(cv::Scalar(0, 0)), cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(image(cv::Rect(40, band + 30, 40, 30)), plain(cv::Scalar(0, 60)), cv::NORM_INF), 0.0);
}

TEST(ModeMap, EachModeIsItsPaletteColour) {
    cv::Mat modes(1, kPixelModes, CV_8U);
    for (int m = 0; m < kPixelModes; ++m) modes.at<uchar>(0, m) = static_cast<uchar>(m);
    const cv::Mat image = modeMapImage(modes);
    for (int m = 0; m < kPixelModes; ++m) EXPECT_EQ(image.at<cv::Vec3b>(0, m), kPixelModeColoursBgr[m]) << m;
    // Four colours a viewer tells apart: no two within 100 levels on every channel.
    for (int a = 0; a < kPixelModes; ++a)
        for (int b = a + 1; b < kPixelModes; ++b)
            EXPECT_GT(cv::norm(cv::Vec3d(kPixelModeColoursBgr[a]) - cv::Vec3d(kPixelModeColoursBgr[b]), cv::NORM_INF),
                      100.0);
}

}  // namespace
}  // namespace analogies

// A camera's modes as --list-cameras says them, and the check of what a camera took against the
// mode asked for (no camera here: the V4L2 listing runs on what is not one, and finds nothing).
#include <gtest/gtest.h>

#include <fstream>

#include "video/camera_modes.hpp"

namespace analogies {
namespace {

TEST(CameraModes, AreSaidALineEachWithTheirRatesFastestFirst) {
    const std::vector<std::string> lines =
        describeCameraModes({{"YUYV", {640, 480}, {30.0, 15.0}}, {"MJPG", {1280, 720}, {29.97}}, {"GREY", {8, 8}, {}}});
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[0], "YUYV 640x480 at 30, 15 fps");
    EXPECT_EQ(lines[1], "MJPG 1280x720 at 29.97 fps");
    EXPECT_EQ(lines[2], "GREY 8x8");
}

TEST(CameraModes, WhatTheCameraTookInsteadIsSaidWithBoth) {
    CameraRequest asked;
    asked.size = {640, 480};
    asked.fps = 30.0;
    asked.format = "MJPG";
    EXPECT_EQ(cameraModeMismatch("/dev/video0", asked, {640, 480}, 29.97, "MJPG"), "") << "30000/1001 is 30";
    EXPECT_EQ(cameraModeMismatch("/dev/video0", asked, {1280, 720}, 10.0, "YUYV"),
              "camera /dev/video0 gives 1280x720, not 640x480; 10 fps, not 30; YUYV, not MJPG "
              "(the modes it takes: analogies live --list-cameras)");
    EXPECT_EQ(cameraModeMismatch("/dev/video0", CameraRequest{}, {1280, 720}, 10.0, "YUYV"), "") << "nothing asked";
}

TEST(CameraModes, WhatIsNoCaptureDeviceListsNone) {
    EXPECT_TRUE(listCameraModes("/dev/null").empty());
    EXPECT_TRUE(listCameraModes("/nonexistent/video0").empty());
    const std::string file = testing::TempDir() + "camera_modes_not_a_device";
    std::ofstream(file) << "not a camera";
    EXPECT_TRUE(listCameraModes(file).empty());
}

}  // namespace
}  // namespace analogies

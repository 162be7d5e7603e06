// What a V4L2 camera can deliver (its pixel formats, frame sizes and rates, as the driver lists
// them), and the choice of one mode for the capture (--camera-size, --camera-fps,
// --camera-format), checked against what the camera took.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace analogies {

struct CameraMode {
    std::string format;  // the fourcc: "YUYV", "MJPG"
    cv::Size size;
    std::vector<double> fps;  // the rates the driver lists for this size, fastest first
};

// The capture modes of a V4L2 device, in the driver's order; empty where it lists none (not a
// capture device, or one that only gives stepwise ranges).
std::vector<CameraMode> listCameraModes(const std::string& device);

// "YUYV 640x480 at 30, 15 fps" a line each.
std::vector<std::string> describeCameraModes(const std::vector<CameraMode>& modes);

// The capture mode asked for; empty members: the camera's own choice.
struct CameraRequest {
    cv::Size size;
    double fps = 0.0;
    std::string format;  // "MJPG" or "YUYV"
    bool any() const { return size.area() > 0 || fps > 0.0 || !format.empty(); }
};

// Why what the camera took differs from what was asked (a size or format it cannot give: it
// picks another), in one line naming the device and both; empty where it took what was asked.
// A rate is compared within 1 fps (drivers round 30000/1001 to 30).
std::string cameraModeMismatch(const std::string& device, const CameraRequest& asked, cv::Size size, double fps,
                               const std::string& format);

}  // namespace analogies

// Still images in the formats other than PNG and JPEG (TIFF, BMP, WebP, PNM, OpenEXR, the first
// frame of a GIF), through OpenCV's imgcodecs and FFmpeg. Those libraries take 0.2 s to load,
// so the `analogies` executable defines these three functions itself: they throw
// NotInThisExecutable, and it hands the command to analogies-full (src/cli/hand_off.hpp).
#pragma once
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace analogies {

// The image in `path`, as imread(IMREAD_ANYDEPTH | IMREAD_ANYCOLOR) gives it; empty where it
// is no image these libraries decode.
cv::Mat decodeOtherImage(const std::string& path);
// Throws IoError unless an image can be written in the format `path`'s extension names.
void checkOtherImageWritable(const std::string& path);
// Encodes `image` in that format; false where the encoder refused it.
bool encodeOtherImage(const std::string& path, const cv::Mat& image, std::vector<uchar>& bytes);

// Thrown where the work needs a library that the running executable does not link.
class NotInThisExecutable : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace analogies

// Where the tests' real footage and photos are, and small helpers the tests share.
#pragma once
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "style/style_folder.hpp"

namespace analogies::test {

// Absolute path of a file under tests/data/debian (scripts/fetch_test_data.sh fetches them). Throws,
// saying to run scripts/setup.sh, where it is missing: a test without its data fails.
std::string dataPath(const std::string& relative);

// The size the quality tests work at: the product's default working size.
inline const cv::Size kQualitySize(320, 240);

// The bundled demo clip of this checkout (recordings/demo.mp4).
std::string demoClip();

// An image of tests/data/debian as BGR 8-bit, centre-cropped to the aspect of `size` and scaled to it.
cv::Mat loadPhoto(const std::string& relative, cv::Size size);

// The default bundled style's pair (styles/oil).
struct StyleImages {
    cv::Mat a, a_prime;
};
StyleImages bundledStyle();
// Every bundled style but texture by numbers (styles/*, in name order).
std::vector<StyleFolder> painterlyStyles();
// Their folder names (styles/NAME), as the parameters of a test per style, and such a name as a
// test's name (letters, digits and _: ink-wash is ink_wash).
std::vector<std::string> painterlyStyleNames();
std::string styleTestName(const testing::TestParamInfo<std::string>& info);

// Uniform random 8-bit texture in [60, 200), reproducible from its seed.
cv::Mat randomTexture(cv::Size size, int seed);

// `image` encoded as PNG and its first `share` (0-1) written to `path` in place, truncating it: a
// file as a paint program that saves in steps leaves it partway.
void writePngInPlace(const std::string& path, const cv::Mat& image, double share = 1.0);

// How many frames a video file decodes to, through the product's own reader.
int countFrames(const std::string& path);

// Every frame of a video file, as decoded.
std::vector<cv::Mat> decodeVideo(const std::string& path);

// Up to `max_frames` frames of a clip of tests/data/debian, scaled to `size`.
std::vector<cv::Mat> loadClip(const std::string& relative, int max_frames, cv::Size size);

}  // namespace analogies::test

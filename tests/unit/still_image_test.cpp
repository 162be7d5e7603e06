// Which inputs are one still image (isStillImage): the rule `video`, `eval` and `labels` share.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "io/frame_reader.hpp"
#include "io/image_io.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

TEST(StillImage, IsAnImageFileNotAPatternAGifOrOtherBytes) {
    const fs::path folder = fs::temp_directory_path() / ("analogies-still-" + std::to_string(getpid()));
    fs::create_directories(folder);
    const cv::Mat grey(16, 16, CV_8UC3, cv::Scalar::all(128));
    writeImage((folder / "0001.png").string(), grey);
    fs::copy_file(folder / "0001.png", folder / "moving.gif");
    std::ofstream(folder / "notes.png") << "not an image";

    EXPECT_TRUE(isStillImage((folder / "0001.png").string()));
    EXPECT_FALSE(isStillImage((folder / "%04d.png").string()))
        << "a pattern is a clip, even where its first frame exists";
    EXPECT_FALSE(isStillImage((folder / "moving.gif").string())) << "a GIF is read as a video";
    EXPECT_FALSE(isStillImage((folder / "notes.png").string())) << "the bytes decide, not the name";
    EXPECT_FALSE(isStillImage((folder / "missing.png").string()));
    fs::remove_all(folder);
}

}  // namespace
}  // namespace analogies

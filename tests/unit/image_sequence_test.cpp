// Image sequence patterns: which names are patterns, the file names they give, the files they match.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "io/image_sequence.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

TEST(ImageSequence, APercentSignTwiceIsALiteralOne) {
    EXPECT_TRUE(isSequencePattern("out/100%%_%03d.png"));
    EXPECT_FALSE(isSequencePattern("out/100%%d.png"));  // the file 100%d.png
    EXPECT_EQ(sequenceFileName("100%%_%03d.png", 7), "100%_007.png");
    EXPECT_EQ(sequenceFileName("%05d_%%.png", 12), "00012_%.png");
    EXPECT_TRUE(matchesSequencePattern("100%%_%03d.png", "100%_007.png"));
    EXPECT_FALSE(matchesSequencePattern("100%%_%03d.png", "100%%_007.png"));
    EXPECT_EQ(outputPatternProblem("%%%05d.png"), "");
    EXPECT_EQ(outputPatternProblem("%%d.png"), "a sequence pattern takes one %d or %0Nd (this has 0)");

    const fs::path folder = fs::temp_directory_path() / ("analogies-sequence-" + std::to_string(getpid()));
    fs::create_directories(folder);
    for (const char* name : {"50%_001.png", "50%_002.png", "50%%_003.png"}) std::ofstream(folder / name) << "x";
    const std::vector<SequenceFrame> frames = sequenceFrames((folder / "50%%_%03d.png").string());
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[1].path, (folder / "50%_002.png").string());
    fs::remove_all(folder);
}

}  // namespace
}  // namespace analogies

// The `analogies video` command line: a real run end to end, and its error paths.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <sstream>

#include "io/video_io.hpp"
#include "support/cli_runner.hpp"
#include "support/media_probe.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

const std::string kClip = std::string(ANALOGIES_SOURCE_DIR) + "/recordings/demo.mp4";

class VideoCommand : public test::TempFolderTest {};

TEST_F(VideoCommand, WritesEveryFramePlayableWithStatsAndModes) {
    const test::Outcome r = test::runCli("video --style oil -i " + kClip + " -o " + path("out.mp4") +
                                         " --size 80x60 --stats " + path("stats.csv") + " --save-modes " +
                                         path("modes.mkv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const int input_frames = test::countFrames(kClip);
    EXPECT_EQ(input_frames, 36);
    EXPECT_EQ(test::countFrames(path("out.mp4")), input_frames);
    EXPECT_EQ(test::countFrames(path("modes.mkv")), input_frames);
    EXPECT_EQ(VideoReader(path("out.mp4")).frameSize(), cv::Size(80, 60));
    std::ifstream csv(path("stats.csv"));
    std::string line;
    int rows = -1;
    while (std::getline(csv, line)) ++rows;
    EXPECT_EQ(rows, input_frames);
    EXPECT_NE(r.output.find("36 frames 80x60"), std::string::npos) << r.output;
    EXPECT_TRUE(partialFiles().empty());
}

TEST_F(VideoCommand, LosslessMkvAndAFrameLimit) {
    const test::Outcome r = test::runCli("video --style oil -i " + kClip + " -o " + path("out.mkv") +
                                         " --size 64x48 --frames 5 --independent");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(test::countFrames(path("out.mkv")), 5);
}

TEST_F(VideoCommand, ADiskThatFillsUpStopsTheRunAndTheFileKeepsEveryFrameWritten) {
    const std::optional<test::Outcome> r = test::runOnRamDisk(
        path("disk"), "size=1600k",
        std::string(ANALOGIES_EXE) + " video --style oil -i " + kClip + " --size 160x120 -o " + path("disk/out.mkv") +
            "; code=$?; ls -A " + path("disk") + "; cp " + path("disk/out.mkv") + " " + path("kept.mkv") + "; exit $code");
    if (!r) GTEST_SKIP() << "no mount namespace here (needs root): skipped";
    EXPECT_EQ(r->exit_code, 1) << r->output;
    std::smatch m;
    const std::regex stopped(path("disk/out.mkv") + ": the disk is full; stopped after (\\d+) frames?, which the output keeps");
    ASSERT_TRUE(std::regex_search(r->output, m, stopped)) << r->output;
    const int kept = std::stoi(m[1]);
    EXPECT_GT(kept, 0);
    EXPECT_LT(kept, 36);
    EXPECT_EQ(test::countFrames(path("kept.mkv")), kept);
    EXPECT_EQ(r->output.find(".partial"), std::string::npos) << "no partial file left: " << r->output;
}

TEST_F(VideoCommand, ADiskWithNoRoomIsRefusedBeforeTheWork) {
    const std::optional<test::Outcome> r = test::runOnRamDisk(
        path("disk"), "size=512k",
        std::string(ANALOGIES_EXE) + " video --style oil -i " + kClip + " --size 160x120 -o " + path("disk/out.mkv") +
            "; code=$?; ls -A " + path("disk") + "; exit $code");
    if (!r) GTEST_SKIP() << "no mount namespace here (needs root): skipped";
    EXPECT_EQ(r->exit_code, 1) << r->output;
    EXPECT_NE(r->output.find(path("disk/out.mkv") + ": the disk is nearly full (0.5 MiB left"), std::string::npos)
        << r->output;
    EXPECT_EQ(r->output.find("frames"), std::string::npos) << "no frame was made: " << r->output;
    EXPECT_EQ(r->output.find("out.mkv\n"), std::string::npos) << "nothing left on the disk: " << r->output;
}

TEST_F(VideoCommand, AReadOnlyDiskIsRefusedBeforeTheWork) {
    const std::optional<test::Outcome> r = test::runOnRamDisk(
        path("disk"), "ro", std::string(ANALOGIES_EXE) + " video --style oil -i " + kClip + " -o " + path("disk/out.mkv"));
    if (!r) GTEST_SKIP() << "no mount namespace here (needs root): skipped";
    EXPECT_EQ(r->exit_code, 2) << r->output;
    EXPECT_NE(r->output.find(path("disk/out.mkv") + ": folder " + path("disk") + " is not writable"), std::string::npos)
        << r->output;
}

TEST_F(VideoCommand, MissingInputIsNamedAndNothingIsWritten) {
    const test::Outcome r = test::runCli("video -i " + path("none.mp4") + " -o " + path("out.mp4"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find(path("none.mp4") + ": no such file"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.mp4")));
}

TEST_F(VideoCommand, AnImageIsNoVideo) {
    cv::imwrite(path("still.png"), cv::Mat(40, 40, CV_8UC3, cv::Scalar(1, 2, 3)));
    const test::Outcome still = test::runCli("video -i " + path("still.png") + " -o " + path("out.mp4"));
    EXPECT_EQ(still.exit_code, 1);
    EXPECT_NE(still.output.find(path("still.png") + ": is a still image, not a video"), std::string::npos) << still.output;
    const test::Outcome clip = test::runCli("image --b " + kClip + " -o " + path("out.png"));
    EXPECT_EQ(clip.exit_code, 1);
    EXPECT_NE(clip.output.find(kClip + ": is a video, not an image"), std::string::npos) << clip.output;
    std::ofstream(path("text.mp4")) << "not a video";
    const test::Outcome text = test::runCli("video -i " + path("text.mp4") + " -o " + path("out.mp4"));
    EXPECT_EQ(text.exit_code, 1);
    EXPECT_NE(text.output.find(path("text.mp4") + ": "), std::string::npos) << text.output;
    EXPECT_FALSE(fs::exists(path("out.mp4")));
}

TEST_F(VideoCommand, ThresholdsOutOfOrderOrRangeAreRefused) {
    const std::string base = "video -i " + kClip + " -o " + path("out.mp4");
    const test::Outcome order = test::runCli(base + " --eps1 0.9 --eps2 0.5");
    EXPECT_EQ(order.exit_code, 2);
    EXPECT_NE(order.output.find("--eps1 must not exceed --eps2"), std::string::npos) << order.output;
    const test::Outcome range = test::runCli(base + " --eps2 2");
    EXPECT_EQ(range.exit_code, 2);
    EXPECT_NE(range.output.find("--eps2 must be a number in [0, 1.01]"), std::string::npos) << range.output;
    const test::Outcome even = test::runCli(base + " --motion-n 4");
    EXPECT_EQ(even.exit_code, 2);
    EXPECT_NE(even.output.find("--motion-n must be odd"), std::string::npos) << even.output;
    const test::Outcome search = test::runCli(base + " --motion sideways");
    EXPECT_EQ(search.exit_code, 2);
    EXPECT_NE(search.output.find("--motion must be one of full|coarse-to-fine"), std::string::npos) << search.output;
    const test::Outcome container = test::runCli("video -i " + kClip + " -o " + path("out.gif"));
    EXPECT_EQ(container.exit_code, 2);
    EXPECT_NE(container.output.find("unknown video format"), std::string::npos) << container.output;
}

TEST_F(VideoCommand, SigintClosesAPlayableFileWithEveryFinishedFrameAndItsAudio) {
    REQUIRE_SHARED_DATA();  // vtest.avi: 795 frames, far more than 4 s make at 160x120; here with a sound
    ASSERT_EQ(test::runShell("ffmpeg -v error -y -i " + test::dataPath("video/vtest.avi") +
                             " -f lavfi -i sine=duration=80 -map 0:v -map 1:a -c:v copy -c:a aac -shortest " +
                             path("sound.avi")).exit_code, 0);
    const test::Outcome r = test::runCli("video --style oil -i " + path("sound.avi") + " --size 160x120 -o " +
                                             path("cut.mp4"),
                                         "timeout --preserve-status -s INT 4");
    EXPECT_EQ(r.exit_code, 130) << r.output;
    const std::regex written("(\\d+) frames 160x120 \\(interrupted");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, written)) << r.output;
    const int frames = std::stoi(m[1]);
    EXPECT_GT(frames, 0);
    EXPECT_LT(frames, 795);
    EXPECT_EQ(test::countFrames(path("cut.mp4")), frames);
    EXPECT_NEAR(test::expectAudioInSync(path("cut.mp4"), {"aac"}), frames / 10.0, 0.1);
    EXPECT_TRUE(partialFiles().empty());
}

// Progress redraws in place only on a terminal; a log or a pipe gets plain lines.
TEST_F(VideoCommand, ProgressRedrawsOnlyOnATerminal) {
    const std::string args = "video -i " + kClip + " --size 64x48 -o " + path("out.mkv");
    const test::Outcome piped = test::runCli(args);
    ASSERT_EQ(piped.exit_code, 0) << piped.output;
    EXPECT_EQ(piped.output.find('\r'), std::string::npos) << piped.output;
    EXPECT_NE(piped.output.find("] 36 frames, "), std::string::npos) << piped.output;
    // script(1) gives the run a terminal.
    const test::Outcome tty = test::runShell("script -qec '" + std::string(ANALOGIES_EXE) + " " + args + "' /dev/null");
    ASSERT_EQ(tty.exit_code, 0) << tty.output;
    EXPECT_NE(tty.output.find("\rvideo ["), std::string::npos) << tty.output;
}

}  // namespace
}  // namespace analogies

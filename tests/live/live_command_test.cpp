// `analogies live` as a user runs it: headless replay, recording with SIGINT, no display.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "io/video_io.hpp"
#include "support/cli_runner.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

long synthesisedCount(const std::string& output) {
    std::smatch m;
    const std::regex line("(\\d+) synthesised");
    return std::regex_search(output, m, line) ? std::stol(m[1]) : -1;
}

class LiveCommand : public test::TempFolderTest {};

TEST_F(LiveCommand, LockStepReplayMakesExactlyTheFramesOfAnalogiesVideo) {
    const test::Outcome live = test::runCli("live --headless --lock-step --no-loop -i " + test::demoClip() +
                                            " --size 64x48 --record " + path("live.mkv"));
    ASSERT_EQ(live.exit_code, 0) << live.output;
    const test::Outcome batch = test::runCli("video -i " + test::demoClip() + " --size 64x48 -o " + path("batch.mkv"));
    ASSERT_EQ(batch.exit_code, 0) << batch.output;
    const std::vector<cv::Mat> a = test::decodeVideo(path("live.mkv")), b = test::decodeVideo(path("batch.mkv"));
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.size(), 36u);
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(cv::norm(a[i], b[i], cv::NORM_INF), 0.0) << "frame " << i;
    EXPECT_EQ(synthesisedCount(live.output), 36) << live.output;
}

TEST_F(LiveCommand, ARecordingAtAnOutputSizeIsWhatVideoWritesAtIt) {
    const std::string sizes = " --size 64x48 --output-size 128x96 --frames 8";
    const test::Outcome live = test::runCli("live --headless --lock-step --no-loop -i " + test::demoClip() + sizes +
                                            " --record " + path("live.mkv"));
    ASSERT_EQ(live.exit_code, 0) << live.output;
    const test::Outcome batch = test::runCli("video -i " + test::demoClip() + sizes + " -o " + path("batch.mkv"));
    ASSERT_EQ(batch.exit_code, 0) << batch.output;
    const std::vector<cv::Mat> a = test::decodeVideo(path("live.mkv")), b = test::decodeVideo(path("batch.mkv"));
    ASSERT_EQ(a.size(), 8u);
    ASSERT_EQ(b.size(), 8u);
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].size(), cv::Size(128, 96));
        EXPECT_EQ(cv::norm(a[i], b[i], cv::NORM_INF), 0.0) << "frame " << i;
    }
}

TEST_F(LiveCommand, TheWorkingSizeFollowsTheMachineUnlessSizeFixesIt) {
    const test::Outcome adapts = test::runCli("live --headless --frames 20 -i " + test::demoClip());
    ASSERT_EQ(adapts.exit_code, 0) << adapts.output;
    EXPECT_TRUE(std::regex_search(adapts.output, std::regex("working size \\d+x\\d+ at the end \\(chosen to keep")))
        << adapts.output;
    const test::Outcome fixed = test::runCli("live --headless --frames 20 --size 96x72 -i " + test::demoClip());
    ASSERT_EQ(fixed.exit_code, 0) << fixed.output;
    EXPECT_EQ(fixed.output.find("working size"), std::string::npos) << fixed.output;
    EXPECT_EQ(fixed.output.find("(auto)"), std::string::npos) << fixed.output;
}

// A source below the ladder's smallest step runs at its own size, a recording from the start too.
TEST_F(LiveCommand, ASmallSourceIsSynthesisedAndRecordedAtItsOwnSize) {
    ASSERT_EQ(test::runShell("ffmpeg -loglevel error -i " + test::demoClip() + " -vf scale=200:150 -c:v ffv1 " +
                             path("small.mkv"))
                  .exit_code,
              0);
    const test::Outcome r =
        test::runCli("live --headless --frames 5 -i " + path("small.mkv") + " --record " + path("rec.mkv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::vector<cv::Mat> recorded = test::decodeVideo(path("rec.mkv"));
    ASSERT_FALSE(recorded.empty()) << r.output;
    EXPECT_EQ(recorded.front().size(), cv::Size(200, 150)) << r.output;
}

TEST_F(LiveCommand, SigintMidRecordingLeavesAPlayableFileWithEveryFrame) {
    const test::Outcome r =
        test::runCli("live --headless -i " + test::demoClip() + " --size 64x48 --record " + path("rec.mp4"),
                     "timeout --preserve-status -s INT 4");
    EXPECT_EQ(r.exit_code, 130) << r.output;
    const long synthesised = synthesisedCount(r.output);
    EXPECT_GT(synthesised, 5) << r.output;
    EXPECT_EQ(static_cast<long>(test::decodeVideo(path("rec.mp4")).size()), synthesised);
    EXPECT_TRUE(partialFiles().empty());
}

TEST_F(LiveCommand, ADiskThatFillsUpEndsTheRecordingWithAPlayableFile) {
    const std::optional<test::Outcome> r =
        test::runOnRamDisk(path("disk"), "size=1600k",
                           std::string(ANALOGIES_EXE) + " live --headless --lock-step -i " + test::demoClip() +
                               " --size 160x120 --frames 100 --record " + path("disk/rec.mkv") + "; code=$?; ls -A " +
                               path("disk") + "; cp " + path("disk/rec.mkv") + " " + path("kept.mkv") + "; exit $code");
    if (!r) GTEST_SKIP() << "no mount namespace here (needs root): skipped";
    EXPECT_EQ(r->exit_code, 1) << r->output;
    std::smatch m;
    const std::regex stopped(path("disk/rec.mkv") +
                             ": the disk is full; the recording was stopped and keeps its (\\d+) frames");
    ASSERT_TRUE(std::regex_search(r->output, m, stopped)) << r->output;
    const int kept = std::stoi(m[1]);
    EXPECT_GT(kept, 0);
    EXPECT_EQ(static_cast<int>(test::decodeVideo(path("kept.mkv")).size()), kept);
    EXPECT_EQ(r->output.find(".partial"), std::string::npos) << r->output;
}

TEST_F(LiveCommand, WithoutADisplayItSuggestsHeadless) {
    const test::Outcome r = test::runCli("live -i " + test::demoClip() + " --frames 3", "env -u DISPLAY");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("no display found"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--headless"), std::string::npos) << r.output;
}

TEST_F(LiveCommand, KeyframesDirMustBeAFolderAndIsTheWindows) {
    std::ofstream(path("notes.txt")) << "a file\n";
    const test::Outcome file =
        test::runCli("live -i " + test::demoClip() + " --keyframes-dir " + path("notes.txt"), "env -u DISPLAY");
    EXPECT_EQ(file.exit_code, 2) << file.output;
    EXPECT_NE(file.output.find("--keyframes-dir " + path("notes.txt") + ": is a file, not a folder"), std::string::npos)
        << file.output;
    const test::Outcome headless =
        test::runCli("live --headless --frames 1 -i " + test::demoClip() + " --keyframes-dir " + path("kf"));
    EXPECT_EQ(headless.exit_code, 2) << headless.output;
    EXPECT_NE(headless.output.find("--keyframes-dir is for the window's keyframes: leave out --headless"),
              std::string::npos)
        << headless.output;
    EXPECT_FALSE(std::filesystem::exists(path("kf")));
}

TEST_F(LiveCommand, AMissingCameraIsNamed) {
    const test::Outcome r = test::runCli("live --headless --camera /dev/video-none --frames 3");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("camera /dev/video-none: not found"), std::string::npos) << r.output;
    for (const char* bad : {"''", "64", "-1", "front", "007"}) {
        const test::Outcome usage = test::runCli(std::string("live --headless --frames 3 --camera ") + bad);
        EXPECT_EQ(usage.exit_code, 2) << bad << "\n" << usage.output;
        EXPECT_NE(usage.output.find("--camera takes a camera's index, 0-63, or its device path"), std::string::npos)
            << bad << "\n"
            << usage.output;
    }
}

TEST_F(LiveCommand, FramesNMakesNFrames) {
    const test::Outcome r = test::runCli("live --headless -i " + test::demoClip() +
                                         " --size 64x48 --frames 7 --record " + path("seven.mkv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(synthesisedCount(r.output), 7) << r.output;
    EXPECT_EQ(test::decodeVideo(path("seven.mkv")).size(), 7u);
}

// The clip it loops on is deleted mid-run: one line naming it, exit 1, and the recording closed
// and playable with every frame made before (today's capture thread aborted the process).
TEST_F(LiveCommand, ASourceThatVanishesEndsTheRunWithAPlayableRecording) {
    std::filesystem::copy_file(test::demoClip(), path("loop.mp4"));
    // The clip goes once the recording has run a while (its partial file is there, then 1.5 s).
    const test::Outcome r = test::runShell(
        "(" + std::string(ANALOGIES_EXE) + " live --headless -i " + path("loop.mp4") +
        " --size 64x48 --seconds 30 --record " + path("rec.mkv") + " & while ! ls " + dir_.string() +
        "/.rec.partial-* >/dev/null 2>&1; do sleep 0.02; done; " + "sleep 1.5; rm " + path("loop.mp4") + "; wait $!)");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("analogies live: error: " + path("loop.mp4") + ": no such file"), std::string::npos)
        << r.output;
    EXPECT_GT(test::decodeVideo(path("rec.mkv")).size(), 5u);
    EXPECT_TRUE(partialFiles().empty());
}

// The camera's capture mode is checked before any camera is opened (none here: bad usage only).
TEST_F(LiveCommand, CameraModeOptionsAreCheckedAndNeedACamera) {
    const struct {
        std::string args, message;
    } cases[] = {
        {"--camera-size 640x480", "--camera-size sets how a camera captures: give --camera DEVICE too"},
        {"--camera 0 --camera-format H264", "--camera-format must be one of MJPG|YUYV, got 'H264'"},
        {"--camera 0 --camera-fps 500", "--camera-fps must be a number in [1, 240], got '500'"},
        {"--camera 0 --camera-size 640", "--camera-size"},
    };
    for (const auto& c : cases) {
        const test::Outcome r = test::runCli("live --headless " + c.args);
        EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ": " << r.output;
    }
}

// A y4m file or stream that ends inside a frame: live says so in one line, as video does, once
// however often the file loops.
TEST_F(LiveCommand, AY4mCutMidFrameIsSaid) {
    ASSERT_EQ(test::runShell("ffmpeg -v error -f lavfi -i testsrc=size=64x48:rate=10 -pix_fmt yuv420p -frames:v 3 "
                             "-f yuv4mpegpipe " +
                             path("full.y4m"))
                  .exit_code,
              0);
    const size_t bytes = std::filesystem::file_size(path("full.y4m"));
    std::filesystem::copy_file(path("full.y4m"), path("cut.y4m"));
    std::filesystem::resize_file(path("cut.y4m"), bytes - 100);
    const std::string cut = ": the stream ends inside frame 3 (after 2 whole frames)";
    const test::Outcome file =
        test::runCli("live --headless --lock-step --frames 6 --size 64x48 -i " + path("cut.y4m"));
    EXPECT_EQ(file.exit_code, 0) << file.output;
    const size_t at = file.output.find(path("cut.y4m") + cut);
    EXPECT_NE(at, std::string::npos) << file.output;
    EXPECT_EQ(file.output.find(cut, at + path("cut.y4m").size() + 1), std::string::npos)
        << "said once: " << file.output;
    const test::Outcome pipe =
        test::runShell(std::string(ANALOGIES_EXE) + " live --headless -i - < " + path("cut.y4m"));
    EXPECT_EQ(pipe.exit_code, 0) << pipe.output;
    EXPECT_NE(pipe.output.find("stdin" + cut), std::string::npos) << pipe.output;
}

// A live recording keeps no audio, and says so.
TEST_F(LiveCommand, ARecordingSaysTheAudioItLeavesOut) {
    ASSERT_EQ(test::runShell("ffmpeg -v error -f lavfi -i testsrc=size=64x48:rate=10:duration=0.5 -f lavfi -i "
                             "sine=duration=0.5 -c:v ffv1 -c:a aac " +
                             path("in.mkv"))
                  .exit_code,
              0);
    const test::Outcome r = test::runCli("live --headless --lock-step --no-loop --size 64x48 -i " + path("in.mkv") +
                                         " --record " + path("rec.mkv"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(path("in.mkv") + ": audio stream 1 (aac) is left out: a live recording holds no audio"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(static_cast<int>(test::decodeVideo(path("rec.mkv")).size()), 5);
}

}  // namespace
}  // namespace analogies

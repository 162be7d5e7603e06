// analogies keyframes, and video --keyframes / --keyframe: frames to paint on, and the paintings
// carried through the clip (issue 24).
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "eval/metrics.hpp"
#include "support/cli_runner.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

// The bundled demo clip: 36 frames.
const std::string kFast = " --size 96x72 --levels 2 --style-cache off";

class KeyframesCommand : public test::TempFolderTest {
protected:
    test::Outcome keyframes(const std::string& args) {
        return test::runCli("keyframes -i " + test::demoClip() + " " + args);
    }
    test::Outcome video(const std::string& args) {
        return test::runCli("video -i " + test::demoClip() + kFast + " " + args);
    }
    // Paints keys/NNNNN-paint.png: the frame turned to its negative.
    void paint(int frame) {
        char name[32];
        std::snprintf(name, sizeof name, "keys/%05d-paint.png", frame);
        cv::Mat image = cv::imread(path(name));
        ASSERT_FALSE(image.empty()) << name;
        cv::imwrite(path(name), cv::Scalar::all(255) - image);
    }
    // Refused with one error line (beside the progress of reading the clip, where it was read).
    void expectNoOutput(const test::Outcome& r, int exit_code) {
        EXPECT_EQ(r.exit_code, exit_code) << r.output;
        size_t errors = 0;
        for (size_t at = r.output.find("analogies video: "); at != std::string::npos;
             at = r.output.find("analogies video: ", at + 1))
            ++errors;
        EXPECT_EQ(errors, 1u) << "one error line: " << r.output;
        EXPECT_FALSE(fs::exists(path("out.mkv")));
        EXPECT_TRUE(partialFiles().empty());
    }
};

TEST_F(KeyframesCommand, WritesEachFrameAndACopyToPaintAtTheWorkingSize) {
    const test::Outcome r = keyframes("--at 0,20,35 --size 96x72 -o " + path("keys"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* name : {"00000", "00020", "00035"}) {
        const cv::Mat frame = cv::imread(path("keys/" + std::string(name) + ".png"));
        const cv::Mat copy = cv::imread(path("keys/" + std::string(name) + "-paint.png"));
        ASSERT_EQ(frame.size(), cv::Size(96, 72)) << name;
        EXPECT_EQ(cv::norm(frame, copy, cv::NORM_INF), 0.0) << name;
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(path("keys")), fs::directory_iterator()), 6);
    // Frame 20 is not frame 0: the frames are the ones asked for.
    EXPECT_GT(cv::norm(cv::imread(path("keys/00000.png")), cv::imread(path("keys/00020.png")), cv::NORM_L1), 0.0);
    EXPECT_NE(r.output.find("--keyframes " + path("keys") + " --size 96x72"), std::string::npos) << r.output;
}

TEST_F(KeyframesCommand, EveryNthFrame) {
    const test::Outcome r = keyframes("--every 10 --size 96x72 -o " + path("keys"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* name : {"00000", "00010", "00020", "00030"})
        EXPECT_TRUE(fs::exists(path("keys/" + std::string(name) + "-paint.png")));
    EXPECT_FALSE(fs::exists(path("keys/00035.png")));
}

TEST_F(KeyframesCommand, APaintingIsNeverOverwrittenAndAFramePastTheEndWritesNothing) {
    ASSERT_EQ(keyframes("--at 0 --size 96x72 -o " + path("keys")).exit_code, 0);
    paint(0);
    const cv::Mat painted = cv::imread(path("keys/00000-paint.png"));
    const test::Outcome again = keyframes("--at 0,5 --size 96x72 -o " + path("keys"));
    EXPECT_EQ(again.exit_code, 1) << again.output;
    EXPECT_NE(again.output.find("keys/00000-paint.png: is there already"), std::string::npos) << again.output;
    EXPECT_EQ(cv::norm(cv::imread(path("keys/00000-paint.png")), painted, cv::NORM_INF), 0.0);
    EXPECT_FALSE(fs::exists(path("keys/00005.png")));
    // A painting saved in another format is a painting of its frame too (video reads it as one).
    fs::rename(path("keys/00000-paint.png"), path("keys/00000-paint.JPG"));
    const test::Outcome jpeg = keyframes("--at 0 --size 96x72 -o " + path("keys"));
    EXPECT_EQ(jpeg.exit_code, 1) << jpeg.output;
    EXPECT_NE(jpeg.output.find("keys/00000-paint.JPG: is there already"), std::string::npos) << jpeg.output;
    EXPECT_FALSE(fs::exists(path("keys/00000-paint.png")));

    const test::Outcome past = keyframes("--at 3,36 -o " + path("late"));
    EXPECT_EQ(past.exit_code, 2) << past.output;
    EXPECT_NE(past.output.find("frame 36 is past the 36 frames"), std::string::npos) << past.output;
    EXPECT_FALSE(fs::exists(path("late")));
    for (const char* bad : {"--at 1,x", "--at 2,2", "--every 0", "--at 1 --every 2", ""})
        EXPECT_EQ(keyframes(std::string(bad) + " -o " + path("k")).exit_code, 2) << bad;
}

// A keyframe's own frame reproduces its painting, and the painting is carried through the clip.
TEST_F(KeyframesCommand, VideoCarriesThePaintingsThroughTheClip) {
    ASSERT_EQ(keyframes("--at 0,35 --size 96x72 -o " + path("keys")).exit_code, 0);
    paint(0);
    paint(35);
    const test::Outcome r = video("--keyframes " + path("keys") + " -o " + path("out.mkv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::vector<cv::Mat> out = test::decodeVideo(path("out.mkv"));
    ASSERT_EQ(out.size(), 36u);
    EXPECT_GE(psnrLuma(out.front(), cv::imread(path("keys/00000-paint.png"))), 30.0);
    EXPECT_GE(psnrLuma(out.back(), cv::imread(path("keys/00035-paint.png"))), 30.0);
    // Mid-clip the output is the negative of its frame, not the frame.
    const test::Outcome mid = keyframes("--at 18 --size 96x72 -o " + path("mid"));
    ASSERT_EQ(mid.exit_code, 0) << mid.output;
    const cv::Mat frame = cv::imread(path("mid/00018.png"));
    EXPECT_GT(psnrLuma(out[18], cv::Scalar::all(255) - frame), psnrLuma(out[18], frame) + 6.0);
}

TEST_F(KeyframesCommand, VideoRefusesBadKeyframesBeforeAnyWork) {
    ASSERT_EQ(keyframes("--at 0,10 --size 96x72 -o " + path("keys")).exit_code, 0);
    // Not painted yet: every copy is still its frame.
    expectNoOutput(video("--keyframes " + path("keys") + " -o " + path("out.mkv")), 1);
    paint(10);
    const std::string painting = path("keys/00010-paint.png");
    expectNoOutput(video("--keyframe 40=" + painting + " -o " + path("out.mkv")), 2);  // past the end
    const test::Outcome short_run = video("--keyframe 10=" + painting + " --frames 8 -o " + path("out.mkv"));
    expectNoOutput(short_run, 2);
    EXPECT_NE(short_run.output.find("paints frame 10, past --frames 8"), std::string::npos) << short_run.output;
    expectNoOutput(video("--keyframe 4=" + painting + " --keyframe 4=" + painting + " -o " + path("out.mkv")), 2);
    expectNoOutput(video("--keyframes " + path("keys") + " --keyframe 10=" + painting + " -o " + path("out.mkv")), 2);
    cv::Mat large;
    cv::resize(cv::imread(painting), large, cv::Size(192, 144));
    cv::imwrite(path("large.png"), large);
    const test::Outcome sized = video("--keyframe 3=" + path("large.png") + " -o " + path("out.mkv"));
    expectNoOutput(sized, 1);
    EXPECT_NE(sized.output.find("192x144, not the frame's 96x72"), std::string::npos) << sized.output;
    fs::create_directory(path("empty"));
    expectNoOutput(video("--keyframes " + path("empty") + " -o " + path("out.mkv")), 1);
    expectNoOutput(video("--keyframe 3=" + painting + " --style oil -o " + path("out.mkv")), 2);
    expectNoOutput(video("--keyframe 3 -o " + path("out.mkv")), 2);
    // A painting is an input: the output may not replace it.
    const test::Outcome same =
        test::runCli("video -i " + test::demoClip() + kFast + " --keyframe 10=" + painting + " -o " + painting);
    EXPECT_EQ(same.exit_code, 2) << same.output;
    EXPECT_TRUE(fs::exists(painting));
}

// A folder that is there is written in whatever its parent's permissions, and one that is not
// writable is refused before the clip is read.
TEST_F(KeyframesCommand, TheFolderItselfMustBeWritableNotItsParent) {
    const std::string disk = path("disk"), keys = path("disk/keys");
    const std::optional<test::Outcome> r =
        test::runOnRamDisk(disk, "size=4m",
                           "mkdir " + keys + " " + disk + "/sealed && mount -t tmpfs -o size=2m tmpfs " + keys +
                               " && mount -o remount,ro " + disk + " && " + ANALOGIES_EXE + " keyframes -i " +
                               test::demoClip() + " --at 3 --size 96x72 -o " + keys + " && ls " + keys + " && " +
                               ANALOGIES_EXE + " keyframes -i " + test::demoClip() + " --at 3 -o " + disk + "/sealed");
    if (!r) GTEST_SKIP() << "no mount namespace here (needs root): skipped";
    EXPECT_EQ(r->exit_code, 2) << r->output;
    EXPECT_NE(r->output.find("00003-paint.png"), std::string::npos) << r->output;
    EXPECT_NE(r->output.find(disk + "/sealed: the folder is not writable"), std::string::npos) << r->output;
}

// The clip's frames go where TMPDIR says, or the run stops: never to /tmp instead.
TEST_F(KeyframesCommand, ATmpdirThatIsNoFolderIsSaid) {
    ASSERT_EQ(keyframes("--at 3 --size 96x72 -o " + path("keys")).exit_code, 0);
    paint(3);
    test::runShell("touch " + path("file"));
    for (const std::string& tmpdir : {path("missing"), path("file")}) {
        const test::Outcome r = test::runCli(
            "video -i " + test::demoClip() + kFast + " --keyframes " + path("keys") + " -o " + path("out.mkv"),
            "TMPDIR=" + tmpdir);
        expectNoOutput(r, 1);
        EXPECT_NE(r.output.find("TMPDIR " + tmpdir + ": no such folder, where the clip's frames would be kept"),
                  std::string::npos)
            << r.output;
    }
}

// TMPDIR fills up in the backward run from frame 35 (25 frames of it), after frames 0-9 are out:
// those are kept, as on a full output.
TEST_F(KeyframesCommand, ATmpdirThatFillsUpInABackwardRunKeepsTheFramesMade) {
    ASSERT_EQ(keyframes("--at 0,10,35 --size 96x72 -o " + path("keys")).exit_code, 0);
    for (int frame : {0, 10, 35}) paint(frame);
    // The clip takes 746 KiB there, the first backward run 338 KiB more, the second 844.
    const std::optional<test::Outcome> r =
        test::runOnRamDisk(path("tmp"), "size=1200k",
                           "TMPDIR=" + path("tmp") + " " + ANALOGIES_EXE + " video -i " + test::demoClip() + kFast +
                               " --keyframes " + path("keys") + " -o " + path("out.mkv"));
    if (!r) GTEST_SKIP() << "no mount namespace here (needs root): skipped";
    EXPECT_EQ(r->exit_code, 1) << r->output;
    EXPECT_NE(r->output.find(path("tmp") + ": the disk is full: the backward runs' frames take 34 KiB a frame"),
              std::string::npos)
        << r->output;
    EXPECT_NE(r->output.find("stopped after 10 frames, which the output keeps"), std::string::npos) << r->output;
    EXPECT_EQ(test::countFrames(path("out.mkv")), 10);
    EXPECT_TRUE(partialFiles().empty());
}

}  // namespace
}  // namespace analogies

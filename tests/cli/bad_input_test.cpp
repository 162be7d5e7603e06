// Whatever is on a user's disk: each bad input gets a one-line error naming the file, a non-zero
// exit and no output left behind; odd but valid inputs just work.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>

#include "support/cli_runner.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

class BadInput : public test::TempFolderTest {
protected:
    std::string style() const { return "--a " + path("a.png") + " --ap " + path("ap.png"); }
    void SetUp() override {
        TempFolderTest::SetUp();
        cv::Mat a(48, 64, CV_8UC3);
        cv::randu(a, 0, 255);
        cv::imwrite(path("a.png"), a);
        cv::imwrite(path("ap.png"), 255 - a);
    }
};

TEST_F(BadInput, GreySixteenBitAndAlphaImagesAreConverted) {
    cv::Mat grey(40, 56, CV_8U), deep(40, 56, CV_16UC3), alpha(40, 56, CV_8UC4);
    cv::randu(grey, 0, 255);
    cv::randu(deep, 0, 65535);
    cv::randu(alpha, 0, 255);
    cv::imwrite(path("grey.png"), grey);
    cv::imwrite(path("deep.png"), deep);
    cv::imwrite(path("alpha.png"), alpha);
    const test::Outcome r = test::runCli("image --a " + path("grey.png") + " --ap " + path("deep.png") + " --b " +
                                         path("alpha.png") + " -o " + path("out.png") + " --levels 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(cv::imread(path("out.png")).size(), cv::Size(56, 40));
}

TEST_F(BadInput, OddSizesWork) {
    cv::Mat b(37, 53, CV_8UC3);
    cv::randu(b, 0, 255);
    cv::imwrite(path("odd.png"), b);
    const test::Outcome r = test::runCli("image " + style() + " --b " + path("odd.png") + " -o " + path("out.png"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(cv::imread(path("out.png")).size(), cv::Size(53, 37));
}

TEST_F(BadInput, AOnePixelImageIsTooSmall) {
    cv::imwrite(path("dot.png"), cv::Mat(1, 1, CV_8UC3, cv::Scalar(5, 6, 7)));
    const test::Outcome r = test::runCli("image " + style() + " --b " + path("dot.png") + " -o " + path("out.png"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find(path("dot.png") + ": 1x1 is smaller than the 8x8 needed by the synthesis"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
}

// One pixel on a side, as an example or as a clip (whose sides, made even, would be 0): one line
// naming the file, before any work, never an OpenCV assertion or an encoder that cannot open.
TEST_F(BadInput, InputsOnePixelWideAreRefusedNamingTheFile) {
    cv::imwrite(path("thin.png"), cv::Mat(5, 1, CV_8UC3, cv::Scalar(5, 6, 7)));
    ASSERT_EQ(test::runShell("ffmpeg -v error -f lavfi -i testsrc=size=64x48:rate=10 -vf scale=1:6 -pix_fmt gray "
                             "-frames:v 3 -c:v ffv1 " +
                             path("thin.mkv"))
                  .exit_code,
              0);
    struct Case {
        std::string args, message;
    };
    const Case cases[] = {
        {"image --a " + path("thin.png") + " --ap " + path("thin.png") + " --b " + path("a.png") + " -o " +
             path("o.png"),
         path("thin.png") + ": 1x5 is smaller than the 8x8 needed by an example pair"},
        {"live --headless --frames 1 --a " + path("thin.png") + " --ap " + path("thin.png"),
         path("thin.png") + ": 1x5 is smaller than the 8x8 needed by an example pair"},
        {"video " + style() + " -i " + path("thin.mkv") + " -o " + path("o.mkv"),
         path("thin.mkv") + ": 1x6 is smaller than the 8x8 needed by the synthesis"},
        {"labels -i " + path("thin.mkv") + " -o " + path("o.mkv"), path("thin.mkv") + ": 1x6 is smaller than the 8x8"},
    };
    for (const Case& c : cases) {
        const test::Outcome r = test::runCli(c.args);
        EXPECT_EQ(r.exit_code, 1) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
    }
    EXPECT_FALSE(fs::exists(path("o.png")));
    EXPECT_FALSE(fs::exists(path("o.mkv")));
}

TEST_F(BadInput, AHugeTargetIsRefusedWithItsSize) {
    // One pixel wider than the largest target: as refused as any larger one, and quick to decode.
    cv::imwrite(path("huge.png"), cv::Mat(16, 4097, CV_8U, cv::Scalar(90)));
    const test::Outcome r = test::runCli("image " + style() + " --b " + path("huge.png") + " -o " + path("out.png"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find(path("huge.png") + ": 4097x16 is larger than the 4096x4096"), std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("--size"), std::string::npos) << "image has no --size to suggest: " << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
}

// A size set by --size that cannot work is the option's fault: said as bad usage, naming it.
TEST_F(BadInput, ASizeThatCannotWorkBlamesTheOption) {
    const test::Outcome large =
        test::runCli("video " + style() + " -i " + test::demoClip() + " --size 5000x4000 -o " + path("o.mkv"));
    EXPECT_EQ(large.exit_code, 2) << large.output;
    EXPECT_NE(large.output.find("--size 5000x4000 is larger than the 4096x4096"), std::string::npos) << large.output;
    const test::Outcome small =
        test::runCli("video " + style() + " -i " + test::demoClip() + " --size 12x8 --levels 3 -o " + path("o.mkv"));
    EXPECT_EQ(small.exit_code, 2) << small.output;
    EXPECT_NE(small.output.find("--size 12x8: the target is too small"), std::string::npos) << small.output;
    EXPECT_FALSE(fs::exists(path("o.mkv")));
}

TEST_F(BadInput, ATruncatedVideoIsAnErrorOrItsDecodableFrames) {
    std::ifstream in(test::demoClip(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(path("cut.mp4"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    const test::Outcome r =
        test::runCli("video " + style() + " -i " + path("cut.mp4") + " -o " + path("out.mp4") + " --size 64x48");
    if (r.exit_code == 0) {
        EXPECT_GT(test::decodeVideo(path("out.mp4")).size(), 0u);
    } else {
        EXPECT_EQ(r.exit_code, 1);
        EXPECT_NE(r.output.find(path("cut.mp4") + ": "), std::string::npos) << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
        EXPECT_FALSE(fs::exists(path("out.mp4")));
    }
}

TEST_F(BadInput, AHeaderThatLiesAboutItsLengthYieldsEveryDecodableFrame) {
    // tree.avi claims 444 frames and decodes 68
    const test::Outcome r = test::runCli("video " + style() + " -i " + test::dataPath("video/tree.avi") + " -o " +
                                         path("tree.mkv") + " --size 64x48");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(test::decodeVideo(path("tree.mkv")).size(), 68u);
}

TEST_F(BadInput, ADecodeErrorMidStreamKeepsTheFramesBeforeItAndSaysSo) {
    std::ifstream in(test::demoClip(), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fill(bytes.begin() + bytes.size() / 2, bytes.begin() + bytes.size() / 2 + bytes.size() / 20, '\xA5');
    std::ofstream(path("damaged.mp4"), std::ios::binary) << bytes;
    const test::Outcome r =
        test::runCli("video " + style() + " -i " + path("damaged.mp4") + " -o " + path("out.mkv") + " --size 64x48");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::smatch m;
    const std::regex ended(path("damaged.mp4") +
                           ": the stream ended after (\\d+) frames, where the container counts 36");
    ASSERT_TRUE(std::regex_search(r.output, m, ended)) << r.output;
    const size_t kept = std::stoul(m[1]);
    EXPECT_GT(kept, 0u);
    EXPECT_LT(kept, 36u);
    EXPECT_EQ(test::decodeVideo(path("out.mkv")).size(), kept);
}

// A short damaged stretch (500 bytes at 30 % of the file) costs the frames it holds, not the rest
// of the clip: decoding goes on after it, and says where.
TEST_F(BadInput, DecodingGoesOnPastADamagedStretch) {
    std::ifstream in(test::demoClip(), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fill(bytes.begin() + bytes.size() * 3 / 10, bytes.begin() + bytes.size() * 3 / 10 + 500, '\xA5');
    std::ofstream(path("damaged.mp4"), std::ios::binary) << bytes;
    const test::Outcome r =
        test::runCli("video " + style() + " -i " + path("damaged.mp4") + " -o " + path("out.mkv") + " --size 64x48");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(path("damaged.mp4") + ": damaged after frame "), std::string::npos) << r.output;
    EXPECT_GE(test::decodeVideo(path("out.mkv")).size(), 30u) << r.output;
}

TEST_F(BadInput, VariableFrameRateKeepsEveryFrameOnceAndSaysSo) {
    const std::string make = "ffmpeg -v error -y -i " + test::demoClip() +
                             " -vf \"setpts='N*N/900/TB'\" -fps_mode passthrough -c:v ffv1 " + path("vfr.mkv");
    ASSERT_EQ(test::runShell(make).exit_code, 0) << "ffmpeg could not make the clip";
    const test::Outcome r =
        test::runCli("video " + style() + " -i " + path("vfr.mkv") + " -o " + path("out.mkv") + " --size 64x48");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string note = path("vfr.mkv") + ": variable frame rate";
    const size_t at = r.output.find(note);
    EXPECT_NE(at, std::string::npos) << r.output;
    EXPECT_EQ(r.output.find(note, at + 1), std::string::npos) << "said once: " << r.output;
    const std::vector<cv::Mat> in_frames = test::decodeVideo(path("vfr.mkv"));
    EXPECT_EQ(in_frames.size(), 36u);
    EXPECT_EQ(test::decodeVideo(path("out.mkv")).size(), in_frames.size());
}

TEST_F(BadInput, AChangeOfResolutionMidStreamIsScaledAndSaidOnce) {
    fs::create_directories(path("seq"));
    for (int i = 0; i < 6; ++i) {
        cv::Mat frame(i < 3 ? 48 : 60, i < 3 ? 64 : 80, CV_8UC3);
        cv::randu(frame, 0, 255);
        cv::imwrite(path("seq/" + std::to_string(i) + ".png"), frame);
    }
    const test::Outcome r = test::runCli("video " + style() + " -i " + path("seq/%d.png") + " -o " + path("out.mkv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("frame 3 is 80x60, not 64x48"), std::string::npos) << r.output;
    const std::vector<cv::Mat> frames = test::decodeVideo(path("out.mkv"));
    ASSERT_EQ(frames.size(), 6u);
    EXPECT_EQ(frames.back().size(), cv::Size(64, 48));
}

TEST_F(BadInput, ExamplePairsThatAreNotImages) {
    std::ofstream(path("notes.png")) << "plain text";
    const test::Outcome r = test::runCli("image --a " + path("notes.png") + " --ap " + path("ap.png") + " --b " +
                                         path("a.png") + " -o " + path("out.png"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find(path("notes.png") + ": not an image"), std::string::npos) << r.output;
}

// Video files take even sides only: an odd --size is refused, naming the option and the sizes
// that work; an odd input is made at its size rounded down to even, said once.
TEST_F(BadInput, OddVideoSizesAreRefusedOrSaid) {
    ASSERT_EQ(test::runShell("ffmpeg -loglevel error -f lavfi -i testsrc=size=161x121:rate=10 -frames:v 3 -c:v ffv1 " +
                             path("odd.mkv"))
                  .exit_code,
              0);
    const test::Outcome sized =
        test::runCli("video " + style() + " -i " + test::demoClip() + " --size 161x121 -o " + path("o.mkv"));
    EXPECT_EQ(sized.exit_code, 2) << sized.output;
    EXPECT_NE(sized.output.find("--size 161x121: video files take even sides only (H.264's 4:2:0 and the writer); "
                                "use --size 160x120 or 162x122"),
              std::string::npos)
        << sized.output;
    EXPECT_FALSE(fs::exists(path("o.mkv")));
    const test::Outcome odd = test::runCli("video " + style() + " -i " + path("odd.mkv") + " -o " + path("even.mp4"));
    EXPECT_EQ(odd.exit_code, 0) << odd.output;
    EXPECT_NE(odd.output.find("161x121 has an odd side; video files take even sides only, so the output is 160x120"),
              std::string::npos)
        << odd.output;
    const std::vector<cv::Mat> frames = test::decodeVideo(path("even.mp4"));
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(frames.front().size(), cv::Size(160, 120));
    const test::Outcome live = test::runCli("live --headless --frames 2 --size 99x75");
    EXPECT_EQ(live.exit_code, 2) << live.output;
    EXPECT_NE(live.output.find("--size 99x75: video files take even sides only"), std::string::npos) << live.output;
}

// A constant rate far from a camera's (a time-lapse, a high-speed camera) is a constant rate:
// no frame retimed, nothing said, and the output plays at the input's rate.
TEST_F(BadInput, ConstantRatesFarFromACamerasAreKept) {
    for (const std::string rate : {"0.25", "1200"}) {
        const std::string clip = path("r" + rate + ".mp4"), out = path("o" + rate + ".mp4");
        ASSERT_EQ(test::runShell("ffmpeg -loglevel error -f lavfi -i testsrc=size=80x60:rate=" + rate +
                                 " -frames:v 4 -c:v libx264 -pix_fmt yuv420p " + clip)
                      .exit_code,
                  0);
        const test::Outcome r = test::runCli("video " + style() + " -i " + clip + " -o " + out);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        EXPECT_EQ(r.output.find("variable frame rate"), std::string::npos) << rate << "\n" << r.output;
        const test::Outcome probe =
            test::runShell("ffprobe -v error -show_entries stream=avg_frame_rate -of csv=p=0 " + out);
        EXPECT_NE(probe.output.find(rate == "1200" ? "1200/1" : "1/4"), std::string::npos) << rate << "\n"
                                                                                           << probe.output;
    }
}

// A JPEG whose EXIF says "rotate 90 degrees clockwise" (orientation 6), as a phone in portrait
// writes it: `jpeg`'s bytes with an APP1 segment carrying only that tag put after SOI.
std::vector<uchar> withExifOrientation6(const std::vector<uchar>& jpeg) {
    const std::vector<uchar> app1 = {0xFF, 0xE1, 0x00, 0x22, 'E',  'x',  'i',  'f',  0, 0,  // APP1, length 34
                                     'I',  'I',  0x2A, 0x00, 0x08, 0x00, 0x00, 0x00,        // TIFF, IFD at 8
                                     0x01, 0x00,                                            // one entry
                                     0x12, 0x01, 0x03, 0x00, 0x01, 0x00, 0x00, 0x00,        // 0x0112, SHORT, 1
                                     0x06, 0x00, 0x00, 0x00,                                // value 6
                                     0x00, 0x00, 0x00, 0x00};                               // no next IFD
    std::vector<uchar> out(jpeg.begin(), jpeg.begin() + 2);
    out.insert(out.end(), app1.begin(), app1.end());
    out.insert(out.end(), jpeg.begin() + 2, jpeg.end());
    return out;
}

TEST_F(BadInput, ExifOrientationIsHonoured) {
    cv::Mat landscape(60, 80, CV_8UC3, cv::Scalar(40, 40, 40));
    landscape(cv::Rect(0, 0, 80, 30)).setTo(cv::Scalar(250, 250, 250));  // white along the top half
    std::vector<uchar> jpeg;
    cv::imencode(".jpg", landscape, jpeg);
    const std::vector<uchar> rotated = withExifOrientation6(jpeg);
    std::ofstream(path("portrait.jpg"), std::ios::binary)
        .write(reinterpret_cast<const char*>(rotated.data()), rotated.size());
    const test::Outcome r =
        test::runCli("image " + style() + " --b " + path("portrait.jpg") + " -o " + path("out.png"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(cv::imread(path("out.png")).size(), cv::Size(60, 80)) << "portrait, as a viewer shows it";
    // Its two-class label map keeps the band where it is: turned clockwise, on the right.
    ASSERT_EQ(
        test::runCli("labels -i " + path("portrait.jpg") + " -o " + path("labels.png") + " --classes 2").exit_code, 0);
    const cv::Mat out = cv::imread(path("labels.png"));
    ASSERT_EQ(out.size(), cv::Size(60, 80));
    cv::Mat grey;
    cv::cvtColor(out, grey, cv::COLOR_BGR2GRAY);
    EXPECT_GT(cv::mean(grey(cv::Rect(40, 0, 20, 80)))[0], cv::mean(grey(cv::Rect(0, 0, 20, 80)))[0] + 100);
}

TEST_F(BadInput, PipesAreRefusedAtOnceNeverAHang) {
    ASSERT_EQ(test::runShell("mkfifo " + path("pipe.png") + " " + path("pipe.mkv")).exit_code, 0);
    const test::Outcome image =
        test::runCli("image " + style() + " --b " + path("pipe.png") + " -o " + path("o.png"), "timeout 20");
    EXPECT_EQ(image.exit_code, 1) << image.output;
    EXPECT_NE(image.output.find(path("pipe.png") + ": is a pipe or a device, not a file"), std::string::npos)
        << image.output;
    const test::Outcome video =
        test::runCli("video " + style() + " -i " + path("pipe.mkv") + " -o " + path("o.mkv"), "timeout 20");
    EXPECT_EQ(video.exit_code, 1) << video.output;
    EXPECT_NE(video.output.find(path("pipe.mkv") + ": is a pipe or a device, not a file"), std::string::npos)
        << video.output;
    for (const std::string& eval :
         {"psnr --a " + path("a.png") + " --b " + path("pipe.png"),
          "flicker -i " + path("pipe.mkv") + " --result " + path("pipe.mkv"),
          "epe --frame0 " + path("a.png") + " --frame1 " + path("a.png") + " --flow " + path("pipe.png")}) {
        const test::Outcome e = test::runCli("eval " + eval, "timeout 20");
        EXPECT_EQ(e.exit_code, 1) << eval << "\n" << e.output;
        EXPECT_NE(e.output.find("is a pipe or a device, not a file"), std::string::npos) << eval << "\n" << e.output;
    }
}

// A sequence that starts at 3, has a gap (7) and a file that does not decode (6): every readable
// frame, in order, and one line for each hole. A real file whose name has a '%' is that file.
TEST_F(BadInput, ImageSequencesSayWhatTheyLeaveOut) {
    fs::create_directory(path("seq"));
    const cv::Mat a = cv::imread(path("a.png"));
    for (int n : {3, 4, 5, 8, 9})
        cv::imwrite(path("seq/" + std::string(n < 10 ? "000" : "00") + std::to_string(n) + ".png"), a);
    std::ofstream(path("seq/0006.png")) << "not an image";
    const test::Outcome r = test::runCli("video " + style() + " -i " + path("seq/%04d.png") + " -o " + path("seq.mkv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(
        r.output.find("seq/0006.png: not an image that can be decoded (or a truncated one): left out of the sequence"),
        std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("no frame numbered 7: the sequence goes on from " + path("seq/0008.png")),
              std::string::npos)
        << r.output;
    EXPECT_EQ(test::decodeVideo(path("seq.mkv")).size(), 5u);
    cv::imwrite(path("100%.png"), a);
    const test::Outcome percent =
        test::runCli("image " + style() + " --b " + path("100%.png") + " -o " + path("p.png"));
    EXPECT_EQ(percent.exit_code, 0) << percent.output;
}

// Each cause said as itself, in one line naming the file: never an OpenCV assertion, a disk that
// is "nearly full", a FIFO that is a terminal, nor libpng's or OpenCV's own lines after ours.
TEST_F(BadInput, OutOfMemoryIsSaidAsSuch) {
    // 120 MB: `analogies` starts in less, and B's first buffers in floats (36 MB each) do not fit,
    // well before the work near its end, which at 250 MB met the limit by turns (under load).
    const std::string limit = "ulimit -v 120000; exec " + std::string(ANALOGIES_EXE);
    if (test::runShell("sh -c '" + limit + " --help'").exit_code != 0)
        GTEST_SKIP() << "the executable does not start under ulimit -v (a sanitizer's shadow memory): skipped";
    ASSERT_EQ(
        test::runShell("ffmpeg -v error -f lavfi -i testsrc=size=2000x1500 -frames:v 1 " + path("big.png")).exit_code,
        0);
    const test::Outcome r = test::runShell("sh -c '" + limit + " image --style-cache off --b " + path("big.png") +
                                           " -o " + path("o.png") + "'");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("analogies image: out of memory (stylize one image"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("OpenCV("), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
}

TEST_F(BadInput, TooFewOpenFilesAreSaidAsEmfileBeforeAnyWork) {
    const test::Outcome r =
        test::runShell("sh -c 'ulimit -n 12; exec " + std::string(ANALOGIES_EXE) + " video " + style() + " -i " +
                       test::demoClip() + " --size 64x48 -o " + path("o.mkv") + "'");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("too many open files (EMFILE) ahead: ulimit -n allows 12"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("o.mkv")));
}

TEST_F(BadInput, TheKernelsFileSystemsAreNamedAsSuch) {
    const test::Outcome in = test::runCli("image " + style() + " --b /proc/self/status -o " + path("o.png"));
    EXPECT_EQ(in.exit_code, 1) << in.output;
    EXPECT_NE(
        in.output.find("/proc/self/status: is a file of the kernel's (/proc, /sys: no stored data), not an image"),
        std::string::npos)
        << in.output;
    const test::Outcome out =
        test::runCli("video " + style() + " -i " + test::demoClip() + " --size 64x48 -o /proc/o.mkv");
    EXPECT_EQ(out.exit_code, 2) << out.output;
    EXPECT_NE(out.output.find("/proc/o.mkv: folder /proc is the kernel's"), std::string::npos) << out.output;
    EXPECT_EQ(out.output.find("full"), std::string::npos) << out.output;
}

TEST_F(BadInput, AProgressDeviceIsNoFifo) {
    const std::string video = std::string(ANALOGIES_EXE) + " video " + style() + " -i " + test::demoClip() +
                              " --size 64x48 -o " + path("o.mkv") + " --progress ";
    const test::Outcome tty = test::runShell("setsid " + video + "/dev/tty < /dev/null");
    EXPECT_EQ(tty.exit_code, 2) << tty.output;
    EXPECT_NE(tty.output.find("--progress /dev/tty: a device that cannot be opened now"), std::string::npos)
        << tty.output;
    EXPECT_EQ(tty.output.find("FIFO"), std::string::npos) << tty.output;
    EXPECT_EQ(test::runShell(video + "/dev/null").exit_code, 0);
}

TEST_F(BadInput, AGifIsReadThroughFfmpeg) {
    ASSERT_EQ(
        test::runShell("ffmpeg -v error -f lavfi -i testsrc=size=64x48:rate=5 -frames:v 3 " + path("b.gif")).exit_code,
        0);
    const test::Outcome r = test::runCli("image " + style() + " --b " + path("b.gif") + " -o " + path("o.png"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(cv::imread(path("o.png")).size(), cv::Size(64, 48));
}

TEST_F(BadInput, AStillFormatThatCannotBeWrittenIsRefusedBeforeAnyWork) {
    const test::Outcome r = test::runCli("image " + style() + " --b " + path("a.png") + " -o " + path("o.exr"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(path("o.exr") + ": OpenCV here cannot write .exr images"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find(" ms "), std::string::npos) << "refused before the synthesis: " << r.output;
}

TEST_F(BadInput, ControlBytesInFileNamesAreEscaped) {
    const test::Outcome r =
        test::runCli("image " + style() + " --b \"$(printf 'a\\nb\\033[31m.png')\" -o " + path("o.png"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("a\\x0ab\\x1b[31m.png: no such file"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find('\x1b'), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
}

TEST_F(BadInput, LibpngAndOpenCvPrintNothingOfTheirOwn) {
    std::ifstream in(path("a.png"), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(path("cut.png"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    const test::Outcome cut = test::runCli("image " + style() + " --b " + path("cut.png") + " -o " + path("o.png"));
    EXPECT_EQ(cut.exit_code, 1) << cut.output;
    EXPECT_NE(cut.output.find(path("cut.png") + ": a truncated PNG (it ends before its IEND chunk)"), std::string::npos)
        << cut.output;
    EXPECT_EQ(cut.output.find("libpng"), std::string::npos) << cut.output;
    const test::Outcome missing = test::runCli("eval style -i " + path("none.png"));
    EXPECT_EQ(missing.exit_code, 1) << missing.output;
    EXPECT_EQ(missing.output.find("[ WARN"), std::string::npos) << missing.output;
    EXPECT_EQ(std::count(missing.output.begin(), missing.output.end(), '\n'), 1) << "one line: " << missing.output;
}

}  // namespace
}  // namespace analogies

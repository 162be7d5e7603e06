// The `analogies video` command line: a real run end to end, and its error paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <sstream>

#include "io/video_io.hpp"
#include "support/cli_runner.hpp"
#include "support/media_probe.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

class VideoCommand : public test::TempFolderTest {};

TEST_F(VideoCommand, WritesEveryFramePlayableWithStatsAndModes) {
    const test::Outcome r =
        test::runCli("video --style oil -i " + test::demoClip() + " -o " + path("out.mp4") + " --size 80x60 --stats " +
                     path("stats.csv") + " --save-modes " + path("modes.mkv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const int input_frames = test::countFrames(test::demoClip());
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

// One column of a --stats file, by its header's name, a value a frame.
std::vector<double> statsColumn(const std::string& csv_path, const std::string& name) {
    std::ifstream csv(csv_path);
    std::string line, cell;
    std::getline(csv, line);
    std::istringstream header(line);
    int column = 0;
    while (std::getline(header, cell, ',') && cell != name) ++column;
    std::vector<double> values;
    if (cell != name) return values;
    while (std::getline(csv, line)) {
        std::istringstream row(line);
        for (int c = 0; c <= column && std::getline(row, cell, ','); ++c) {
        }
        values.push_back(std::stod(cell));
    }
    return values;
}

// Energy of the finest detail: the mean absolute Laplacian of the luminance.
double fineDetail(const cv::Mat& bgr) {
    cv::Mat grey, laplacian;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::Laplacian(grey, laplacian, CV_32F);
    return cv::mean(cv::abs(laplacian))[0];
}

TEST_F(VideoCommand, AnOutputLargerThanTheWorkingSizeHasThePaintingsDetail) {
    // One clip synthesised at 80x60, written at 80x60 and at 160x120.
    const std::string run = "video --style oil -i " + test::demoClip() + " --size 80x60 --frames 3 -o ";
    const test::Outcome small =
        test::runCli(run + path("small.mkv") + " --output-size 80x60 --stats " + path("small.csv"));
    const test::Outcome large =
        test::runCli(run + path("large.mkv") + " --output-size 160x120 --stats " + path("large.csv"));
    ASSERT_EQ(small.exit_code, 0) << small.output;
    ASSERT_EQ(large.exit_code, 0) << large.output;
    EXPECT_NE(large.output.find("synthesised at 80x60, written at 160x120"), std::string::npos) << large.output;
    EXPECT_NE(large.output.find("3 frames 160x120"), std::string::npos) << large.output;
    const std::vector<cv::Mat> smalls = test::decodeVideo(path("small.mkv")),
                               larges = test::decodeVideo(path("large.mkv"));
    ASSERT_EQ(smalls.size(), 3u);
    ASSERT_EQ(larges.size(), 3u);
    for (size_t i = 0; i < smalls.size(); ++i) {
        ASSERT_EQ(larges[i].size(), cv::Size(160, 120));
        // The same picture: scaled down, the large frame is the small one...
        cv::Mat down, up;
        cv::resize(larges[i], down, smalls[i].size(), 0, 0, cv::INTER_AREA);
        EXPECT_GT(cv::PSNR(down, smalls[i]), 25.0) << i;
        // ...and it has the painting's fine detail, which the small one scaled up lacks.
        cv::resize(smalls[i], up, larges[i].size(), 0, 0, cv::INTER_LINEAR);
        std::printf("frame %zu: fine detail %.2f written large, %.2f scaled up\n", i, fineDetail(larges[i]),
                    fineDetail(up));
        EXPECT_GT(fineDetail(larges[i]), 1.5 * fineDetail(up)) << i;
    }
    // --stats times the detail, made on the writing thread: nothing to make at the working size.
    EXPECT_EQ(statsColumn(path("small.csv"), "output_ms"), std::vector<double>(3, 0.0));
    const std::vector<double> output_ms = statsColumn(path("large.csv"), "output_ms");
    ASSERT_EQ(output_ms.size(), 3u);
    for (double ms : output_ms) EXPECT_GT(ms, 0.0);
}

// Widths that are no multiple of swscale's blocks: its conversion to BGR wrote past the frame's
// rows (200x150 corrupted the heap). Each frame as FFmpeg's own command converts it.
TEST_F(VideoCommand, FramesOfAnyWidthAreDecodedWhole) {
    for (const char* size : {"200x150", "232x174", "250x188", "120x90", "322x242"}) {
        const std::string clip = path(std::string(size) + ".mp4"), raw = path(std::string(size) + ".bgr");
        ASSERT_EQ(test::runShell(std::string("ffmpeg -loglevel error -f lavfi -i testsrc=size=") + size +
                                 ":rate=10 -frames:v 3 -pix_fmt yuv420p " + clip + " && ffmpeg -loglevel error -i " +
                                 clip + " -pix_fmt bgr24 -f rawvideo " + raw)
                      .exit_code,
                  0);
        std::ifstream in(raw, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        VideoReader reader(clip);
        const cv::Size frame_size = reader.frameSize();
        ASSERT_EQ(bytes.size(), 3u * frame_size.area() * 3) << size;
        int frames = 0;
        for (cv::Mat frame; reader.read(frame); ++frames) {
            ASSERT_EQ(frame.size(), frame_size) << size;
            const cv::Mat ffmpeg(frame_size, CV_8UC3, const_cast<char*>(bytes.data()) + 3 * frame_size.area() * frames);
            EXPECT_LE(cv::norm(frame, ffmpeg, cv::NORM_INF), 2.0) << size << " frame " << frames;
        }
        EXPECT_EQ(frames, 3) << size;
    }
    // And written: the encoder's swscale reads the BGR rows the same way.
    const test::Outcome r = test::runCli("video --style oil -i " + path("250x188.mp4") + " -o " + path("out.mp4"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(test::decodeVideo(path("out.mp4")).size(), 3u);
}

TEST_F(VideoCommand, AnInputLongerThan640IsSynthesisedAt640AndWrittenAtItsOwnSize) {
    fs::create_directories(path("seq"));
    const cv::Mat photo = test::loadPhoto("stills/fruits.jpg", {700, 100});
    for (const char* name : {"seq/0000.png", "seq/0001.png"}) cv::imwrite(path(name), photo);
    const test::Outcome r = test::runCli("video --style oil -i " + path("seq/%04d.png") + " -o " + path("out.mkv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("synthesised at 640x92, written at 700x100 (--size and --output-size choose others)"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(VideoReader(path("out.mkv")).frameSize(), cv::Size(700, 100));
    EXPECT_EQ(test::countFrames(path("out.mkv")), 2);
}

TEST_F(VideoCommand, OneInputGivesOneFilesBytesInEveryContainer) {
    for (const std::string name : {"out.mkv", "out.mp4", "out.avi"}) {
        const std::string run = "video --style oil -i " + test::demoClip() + " --size 64x48 --frames 3 -o ";
        ASSERT_EQ(test::runCli(run + path("1-" + name)).exit_code, 0);
        ASSERT_EQ(test::runCli(run + path("2-" + name)).exit_code, 0);
        EXPECT_EQ(test::runShell("cmp " + path("1-" + name) + " " + path("2-" + name)).exit_code, 0) << name;
    }
}

TEST_F(VideoCommand, LosslessMkvAndAFrameLimit) {
    const test::Outcome r = test::runCli("video --style oil -i " + test::demoClip() + " -o " + path("out.mkv") +
                                         " --size 64x48 --frames 5 --independent");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(test::countFrames(path("out.mkv")), 5);
}

TEST_F(VideoCommand, ADiskThatFillsUpStopsTheRunAndTheFileKeepsEveryFrameWritten) {
    const std::optional<test::Outcome> r =
        test::runOnRamDisk(path("disk"), "size=1600k",
                           std::string(ANALOGIES_EXE) + " video --style oil -i " + test::demoClip() +
                               " --size 160x120 -o " + path("disk/out.mkv") + "; code=$?; ls -A " + path("disk") +
                               "; cp " + path("disk/out.mkv") + " " + path("kept.mkv") + "; exit $code");
    if (!r) GTEST_SKIP() << "no mount namespace here (needs root): skipped";
    EXPECT_EQ(r->exit_code, 1) << r->output;
    std::smatch m;
    const std::regex stopped(path("disk/out.mkv") +
                             ": the disk is full; stopped after (\\d+) frames?, which the output keeps");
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
        std::string(ANALOGIES_EXE) + " video --style oil -i " + test::demoClip() + " --size 160x120 -o " +
            path("disk/out.mkv") + "; code=$?; ls -A " + path("disk") + "; exit $code");
    if (!r) GTEST_SKIP() << "no mount namespace here (needs root): skipped";
    EXPECT_EQ(r->exit_code, 1) << r->output;
    EXPECT_NE(r->output.find(path("disk/out.mkv") + ": the disk is nearly full (0.5 MiB left"), std::string::npos)
        << r->output;
    EXPECT_EQ(r->output.find("frames"), std::string::npos) << "no frame was made: " << r->output;
    EXPECT_EQ(r->output.find("out.mkv\n"), std::string::npos) << "nothing left on the disk: " << r->output;
}

TEST_F(VideoCommand, AReadOnlyDiskIsRefusedBeforeTheWork) {
    const std::optional<test::Outcome> r = test::runOnRamDisk(
        path("disk"), "ro",
        std::string(ANALOGIES_EXE) + " video --style oil -i " + test::demoClip() + " -o " + path("disk/out.mkv"));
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
    EXPECT_NE(still.output.find(path("still.png") + ": is a still image, not a video"), std::string::npos)
        << still.output;
    const test::Outcome clip = test::runCli("image --b " + test::demoClip() + " -o " + path("out.png"));
    EXPECT_EQ(clip.exit_code, 1);
    EXPECT_NE(clip.output.find(test::demoClip() + ": is a video, not an image"), std::string::npos) << clip.output;
    std::ofstream(path("text.mp4")) << "not a video";
    const test::Outcome text = test::runCli("video -i " + path("text.mp4") + " -o " + path("out.mp4"));
    EXPECT_EQ(text.exit_code, 1);
    EXPECT_NE(text.output.find(path("text.mp4") + ": "), std::string::npos) << text.output;
    EXPECT_FALSE(fs::exists(path("out.mp4")));
}

TEST_F(VideoCommand, ThresholdsOutOfOrderOrRangeAreRefused) {
    const std::string base = "video -i " + test::demoClip() + " -o " + path("out.mp4");
    const test::Outcome order = test::runCli(base + " --eps1 0.9 --eps2 0.5");
    EXPECT_EQ(order.exit_code, 2);
    EXPECT_NE(order.output.find("eps1 must not exceed eps2, got eps1 0.9 > eps2 0.5"), std::string::npos)
        << order.output;
    const test::Outcome range = test::runCli(base + " --eps2 2");
    EXPECT_EQ(range.exit_code, 2);
    EXPECT_NE(range.output.find("--eps2 must be a number in [0, 1.01]"), std::string::npos) << range.output;
    const test::Outcome even = test::runCli(base + " --motion-n 4");
    EXPECT_EQ(even.exit_code, 2);
    EXPECT_NE(even.output.find("--motion-n must be an odd whole number in [1, 9]"), std::string::npos) << even.output;
    const test::Outcome search = test::runCli(base + " --motion sideways");
    EXPECT_EQ(search.exit_code, 2);
    EXPECT_NE(search.output.find("--motion must be one of full|coarse-to-fine"), std::string::npos) << search.output;
    const test::Outcome container = test::runCli("video -i " + test::demoClip() + " -o " + path("out.gif"));
    EXPECT_EQ(container.exit_code, 2);
    EXPECT_NE(container.output.find("unknown video format"), std::string::npos) << container.output;
}

TEST_F(VideoCommand, SigintClosesAPlayableFileWithEveryFinishedFrameAndItsAudio) {
    // vtest.avi twice: 1590 frames, with a sound. At 320x240 they take about eight times the 4 s
    // before the signal (795 frames at 160x120 came to under 4 s once the engine was faster).
    constexpr int kFrames = 2 * 795;
    ASSERT_EQ(test::runShell("ffmpeg -v error -y -stream_loop 1 -i " + test::dataPath("video/vtest.avi") +
                             " -f lavfi -i sine=duration=160 -map 0:v -map 1:a -c:v copy -c:a aac -shortest " +
                             path("sound.avi"))
                  .exit_code,
              0);
    const test::Outcome r =
        test::runCli("video --style oil -i " + path("sound.avi") + " --size 320x240 -o " + path("cut.mp4"),
                     "timeout --preserve-status -s INT 4");
    EXPECT_EQ(r.exit_code, 130) << r.output;
    const std::regex written("(\\d+) frames 320x240 \\(interrupted");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, written)) << r.output;
    const int frames = std::stoi(m[1]);
    EXPECT_GT(frames, 0);
    EXPECT_LT(frames, kFrames);
    EXPECT_EQ(test::countFrames(path("cut.mp4")), frames);
    EXPECT_NEAR(test::expectAudioInSync(path("cut.mp4"), {"aac"}), frames / 10.0, 0.1);
    EXPECT_TRUE(partialFiles().empty());
}

// Three sources joined, 8 frames each: the cuts are at frames 8 and 16.
class ShotCutsCommand : public VideoCommand {
protected:
    void SetUp() override {
        VideoCommand::SetUp();
        ASSERT_EQ(test::runShell("ffmpeg -v error -f lavfi -i testsrc=size=96x72:rate=10 -f lavfi -i "
                                 "testsrc2=size=96x72:rate=10 -f lavfi -i mandelbrot=size=96x72:rate=10 "
                                 "-filter_complex "
                                 "\"[0:v]trim=end_frame=8[a];[1:v]trim=end_frame=8,setpts=PTS-STARTPTS[b];"
                                 "[2:v]trim=end_frame=8,setpts=PTS-STARTPTS[c];[a][b][c]concat=n=3:v=1:a=0[v]\" "
                                 "-map [v] -frames:v 24 -c:v ffv1 " +
                                 path("joined.mkv"))
                      .exit_code,
                  0);
    }
    std::string read(const std::string& name) const {
        std::ifstream in(path(name));
        return std::string(std::istreambuf_iterator<char>(in), {});
    }
};

TEST_F(ShotCutsCommand, ProgressStatsAndSummarySayEachCut) {
    const test::Outcome r = test::runCli("video --style oil -i " + path("joined.mkv") + " -o " + path("out.mkv") +
                                         " --progress " + path("progress.txt") + " --stats " + path("stats.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("out.mkv: 24 frames 96x72, 2 shot cuts: frames 8, 16\n"), std::string::npos) << r.output;
    const std::string progress = read("progress.txt");
    std::vector<std::string> cuts;
    const std::regex cut_line("cut_frame=(\\d+)\n");
    for (auto it = std::sregex_iterator(progress.begin(), progress.end(), cut_line); it != std::sregex_iterator(); ++it)
        cuts.push_back((*it)[1]);
    EXPECT_EQ(cuts, (std::vector<std::string>{"8", "16"})) << progress;
    std::istringstream csv(read("stats.csv"));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line.rfind("frame,first,cut,", 0), 0u) << line;
    std::vector<std::string> cut_rows;
    while (std::getline(csv, line))
        if (line.find(",1,1,") != std::string::npos) cut_rows.push_back(line.substr(0, line.find(',')));
    EXPECT_EQ(cut_rows, (std::vector<std::string>{"8", "16"}));
}

TEST_F(ShotCutsCommand, OffFindsNone) {
    const test::Outcome r = test::runCli("video --style oil -i " + path("joined.mkv") + " -o " + path("out.mkv") +
                                         " --cuts off --progress " + path("progress.txt"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(read("progress.txt").find("cut_frame="), std::string::npos);
    EXPECT_EQ(r.output.find("shot cut"), std::string::npos) << r.output;
}

TEST_F(ShotCutsCommand, LiveAndBenchVideoSayTheCutsTheyFound) {
    const test::Outcome live = test::runCli("live --headless --lock-step --no-loop --size 96x72 --style oil -i " +
                                            path("joined.mkv") + " --progress " + path("progress.txt"));
    ASSERT_EQ(live.exit_code, 0) << live.output;
    EXPECT_NE(live.output.find("shot cuts: 2, the last at frame 16\n"), std::string::npos) << live.output;
    EXPECT_NE(read("progress.txt").find("cuts=2\nprogress=end\n"), std::string::npos) << read("progress.txt");
    const test::Outcome bench = test::runCli("bench video --style oil -i " + path("joined.mkv") +
                                             " --size 96x72 --frames 24 --independent-frames 0 --first-frames 0");
    ASSERT_EQ(bench.exit_code, 0) << bench.output;
    EXPECT_NE(bench.output.find("found 2 shot cuts: frames 8, 16 ("), std::string::npos) << bench.output;
}

// video, live and bench video take the temporal options alike, and refuse bad ones in one line.
TEST_F(ShotCutsCommand, BadCutOptionsAreOneLineAndExitTwo) {
    const std::string in = " -i " + path("joined.mkv");
    for (const std::string& command : {"video -o " + path("out.mkv") + in, "live --headless" + in, "bench video" + in})
        for (const auto& [option, message] :
             {std::pair<std::string, std::string>{"--cuts maybe", "--cuts must be one of off|auto, got 'maybe'\n"},
              {"--cut-threshold -1", "--cut-threshold must be a number in [1.5, 100], got '-1'\n"},
              {"--cuts off --cut-threshold 5", "--cut-threshold sets how cuts are found: not with --cuts off\n"}}) {
            const test::Outcome r = test::runCli(command + " " + option);
            EXPECT_EQ(r.exit_code, 2) << command << " " << option;
            EXPECT_NE(r.output.find(message), std::string::npos) << command << " " << option << ": " << r.output;
            EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
        }
}

// Progress redraws in place only on a terminal; a log or a pipe gets plain lines.
TEST_F(VideoCommand, ProgressRedrawsOnlyOnATerminal) {
    const std::string args = "video -i " + test::demoClip() + " --size 64x48 -o " + path("out.mkv");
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

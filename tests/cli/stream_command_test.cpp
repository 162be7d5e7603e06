// Pipes in ffmpeg's convention (-i - reads y4m from stdin, -o - writes it to stdout) for
// `video` and `live --headless`, with ffmpeg on both sides; and numbered image sequences out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "io/video_io.hpp"
#include "support/cli_runner.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

constexpr int kFrames = 12;
constexpr size_t kFrameBytes = 80 * 60 * 3 / 2;  // yuv420p at 80x60

std::string contents(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream all;
    all << in.rdbuf();
    return all.str();
}

// Runs a bash pipeline; its output is what each stage wrote to stderr (stdout is redirected
// inside the command), and the exit code is the listed stages', space-separated.
test::Outcome runPipeline(const std::string& pipeline) {
    std::ofstream script("pipeline.sh");
    script << pipeline << "\necho \"stages=${PIPESTATUS[*]}\"\n";
    script.close();
    test::Outcome r = test::runShell("bash pipeline.sh");
    fs::remove("pipeline.sh");
    return r;
}

std::string stages(const test::Outcome& r) {
    std::smatch m;
    return std::regex_search(r.output, m, std::regex("stages=([0-9 ]+)")) ? m[1].str() : "none";
}

class StreamCommand : public test::TempFolderTest {
protected:
    void SetUp() override {
        TempFolderTest::SetUp();
        fs::current_path(dir_);
        // The input as ffmpeg pipes it: 12 frames of the bundled clip, 80x60, yuv420p.
        ASSERT_EQ(test::runShell("ffmpeg -v error -i " + test::demoClip() +
                                 " -vf scale=80:60 -frames:v 12 -pix_fmt yuv420p "
                                 "-f yuv4mpegpipe in.y4m")
                      .exit_code,
                  0);
    }
    void TearDown() override {
        fs::current_path(fs::temp_directory_path());
        TempFolderTest::TearDown();
    }
    // The reference: the same frames from a file, to a file.
    void writeReference(const std::string& command) {
        const test::Outcome r = test::runCli(command + " --style oil -i in.y4m -o ref.y4m");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        ASSERT_EQ(test::runShell("ffmpeg -v error -i ref.y4m -f rawvideo ref.yuv").exit_code, 0);
        ASSERT_EQ(fs::file_size("ref.yuv"), kFrames * kFrameBytes);
    }
};

TEST_F(StreamCommand, VideoThroughFfmpegOnBothSidesEqualsTheFileOutput) {
    writeReference("video");
    const test::Outcome r = runPipeline("ffmpeg -v error -i " + test::demoClip() +
                                        " -vf scale=80:60 -frames:v 12 -pix_fmt yuv420p "
                                        "-f yuv4mpegpipe - | " +
                                        test::analogiesExe() +
                                        " video --style oil -i - -o - 2>video.log | "
                                        "ffmpeg -v error -f yuv4mpegpipe -i - -f rawvideo out.yuv");
    EXPECT_EQ(stages(r), "0 0 0") << r.output << contents("video.log");
    EXPECT_EQ(contents("out.yuv"), contents("ref.yuv")) << "frames differ from -o ref.y4m";
    EXPECT_NE(contents("video.log").find("stdout: 12 frames 80x60"), std::string::npos) << contents("video.log");
    // Into an encoder, as the README's recipe does.
    const test::Outcome mp4 = runPipeline("cat in.y4m | " + test::analogiesExe() +
                                          " video --style oil -i - -o - 2>/dev/null | "
                                          "ffmpeg -v error -f yuv4mpegpipe -i - out.mp4");
    EXPECT_EQ(stages(mp4), "0 0 0") << mp4.output;
    EXPECT_EQ(test::countFrames("out.mp4"), kFrames);
    EXPECT_EQ(VideoReader("out.mp4").frameSize(), cv::Size(80, 60));
}

TEST_F(StreamCommand, StdoutHoldsTheStreamAndNothingElse) {
    writeReference("video");
    const test::Outcome r =
        runPipeline(test::analogiesExe() + " video --style oil -i - -o - --stats stats.csv < in.y4m > out.y4m");
    EXPECT_EQ(stages(r), "0") << r.output;
    EXPECT_EQ(contents("out.y4m"), contents("ref.y4m"));
    EXPECT_TRUE(fs::exists("stats.csv"));
}

TEST_F(StreamCommand, LiveHeadlessThroughFfmpegOnBothSidesKeepsEveryFrameAndItsSize) {
    writeReference("video");  // in lock-step, live synthesises what video does
    const test::Outcome r = runPipeline("ffmpeg -v error -i " + test::demoClip() +
                                        " -vf scale=80:60 -frames:v 12 -pix_fmt yuv420p "
                                        "-f yuv4mpegpipe - | " +
                                        test::analogiesExe() +
                                        " live --headless --lock-step --style oil -i - -o - "
                                        "2>live.log | ffmpeg -v error -f yuv4mpegpipe -i - -f rawvideo out.yuv");
    EXPECT_EQ(stages(r), "0 0 0") << r.output << contents("live.log");
    EXPECT_EQ(fs::file_size("out.yuv"), kFrames * kFrameBytes) << contents("live.log");
    EXPECT_EQ(contents("out.yuv"), contents("ref.yuv"));
    EXPECT_NE(contents("live.log").find("12 synthesised"), std::string::npos) << contents("live.log");
}

TEST_F(StreamCommand, AReaderThatStopsEndsTheRunWith141) {
    for (const std::string command : {"video --style oil -i in.y4m -o - --stats stats.csv",
                                      "live --headless --lock-step --style oil -i - -o - < in.y4m"}) {
        const test::Outcome r =
            runPipeline(test::analogiesExe() + " " + command + " 2>err.log | head -c 9000 > /dev/null");
        EXPECT_EQ(stages(r), "141 0") << command << "\n" << r.output << contents("err.log");
        EXPECT_NE(contents("err.log").find("stdout: the reader closed the stream after"), std::string::npos)
            << contents("err.log");
    }
    // The stats of the frames the reader was given are kept.
    EXPECT_EQ(contents("stats.csv").rfind("frame,first,cut,", 0), 0u) << contents("stats.csv");
}

TEST_F(StreamCommand, AReaderThatIsGoneEndsTheRunWhileStdinIsSilent) {
    // Two frames in, then stdin held open: the frames read ahead wait on it when the first write
    // finds stdout's reader gone. The run must end then, not when stdin does.
    std::ofstream("silent.py") << "import os, subprocess, sys\n"
                                  "r, w = os.pipe()\n"
                                  "os.close(r)\n"
                                  "p = subprocess.Popen(sys.argv[1:], stdin=subprocess.PIPE, stdout=w, "
                                  "stderr=open('err.log', 'w'))\n"
                                  "os.close(w)\n"
                                  "data = open('in.y4m', 'rb').read()\n"
                                  "p.stdin.write(data[:data.index(b'\\n') + 1 + 2 * (6 + "
                               << kFrameBytes
                               << ")])\n"
                                  "p.stdin.flush()\n"
                                  "try:\n"
                                  "    print('rc=%d' % p.wait(timeout=30))\n"
                                  "except subprocess.TimeoutExpired:\n"
                                  "    p.kill()\n"
                                  "    print('rc=hung')\n";
    const test::Outcome r =
        test::runShell("python3 silent.py " + test::analogiesExe() + " video --style oil -i - -o -");
    EXPECT_NE(r.output.find("rc=141"), std::string::npos) << r.output << contents("err.log");
    EXPECT_NE(contents("err.log").find("stdout: the reader closed the stream after 0 frames"), std::string::npos)
        << contents("err.log");
}

TEST_F(StreamCommand, AnUpstreamThatEndsInsideAFrameEndsTheStreamThereKeepingWholeFrames) {
    const size_t header = contents("in.y4m").find('\n') + 1, frame = 6 + kFrameBytes;
    const test::Outcome r = runPipeline("head -c " + std::to_string(header + 5 * frame + 100) + " in.y4m | " +
                                        test::analogiesExe() + " video --style oil -i - -o cut.mkv");
    EXPECT_EQ(stages(r), "0 0") << r.output;
    EXPECT_NE(r.output.find("stdin: the stream ends inside frame 6 (after 5 whole frames)"), std::string::npos)
        << r.output;
    EXPECT_EQ(test::countFrames("cut.mkv"), 5);
}

TEST_F(StreamCommand, BadStreamsAndTwoStreamsToStdoutAreRefusedInOneLine) {
    std::ofstream("junk.txt") << "hello\n";
    const test::Outcome junk = runPipeline(test::analogiesExe() + " video --style oil -i - -o out.mkv < junk.txt");
    EXPECT_EQ(stages(junk), "1");
    EXPECT_NE(junk.output.find("stdin: not a y4m stream"), std::string::npos) << junk.output;
    const test::Outcome empty = runPipeline(test::analogiesExe() + " video --style oil -i - -o out.mkv < /dev/null");
    EXPECT_NE(empty.output.find("stdin: the stream is empty"), std::string::npos) << empty.output;
    const test::Outcome twice = test::runCli("video --style oil -i in.y4m -o - --stats -");
    EXPECT_EQ(twice.exit_code, 2);
    EXPECT_NE(twice.output.find("--stats - is the same file as -o -"), std::string::npos) << twice.output;
    // The mode map is exact colours, which y4m's 4:2:0 does not keep: no stdout for it.
    const test::Outcome modes = test::runCli("video --style oil -i in.y4m -o out.mkv --save-modes -");
    EXPECT_EQ(modes.exit_code, 2);
    EXPECT_NE(modes.output.find("--save-modes -: this option takes no standard input or output"), std::string::npos)
        << modes.output;
    EXPECT_FALSE(fs::exists("out.mkv"));
}

TEST_F(StreamCommand, AStopRequestEndsARunWhoseReaderHasStalled) {
    // The reader takes nothing (sleep holds the FIFO open). Once the writer waits in poll() on
    // the full pipe (the input is a file: no other wait polls), SIGINT must end the run at once.
    const test::Outcome r = runPipeline(
        "mkfifo stalled; sleep 60 < stalled >/dev/null 2>&1 & reader=$!; " + test::analogiesExe() +
        " video --style oil -i in.y4m -o - > stalled 2>err.log & pid=$!; (sleep 40; kill -9 $pid) >/dev/null 2>&1 & "
        "watchdog=$!; for i in $(seq 300); do cat /proc/$pid/task/*/wchan 2>/dev/null | grep -q poll && break; "
        "sleep 0.1; done; start=$(date +%s%N); kill -INT $pid; wait $pid; rc=$?; end=$(date +%s%N); "
        "echo \"rc=$rc ms=$(( (end - start) / 1000000 ))\"; pkill -P $watchdog; kill $reader $watchdog; true");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex("rc=([0-9]+) ms=([0-9]+)"))) << r.output;
    EXPECT_EQ(m[1].str(), "130") << contents("err.log");
    EXPECT_LT(std::stoi(m[2]), 3000) << "ms from SIGINT to the end";
    EXPECT_NE(contents("err.log").find("stdout: stopped while its reader took nothing"), std::string::npos)
        << contents("err.log");
}

TEST_F(StreamCommand, LinksDevicesAndOverlappingSequencesAreRefusedAsOutputs) {
    fs::create_symlink("target.csv", "link.csv");
    const test::Outcome link = test::runCli("video --style oil -i in.y4m -o out.y4m --stats link.csv");
    EXPECT_EQ(link.exit_code, 2);
    EXPECT_NE(link.output.find("--stats link.csv is a symbolic link"), std::string::npos) << link.output;
    ASSERT_EQ(test::runShell("mkfifo fifo.csv").exit_code, 0);
    const test::Outcome fifo = test::runCli("video --style oil -i in.y4m -o out.y4m --stats fifo.csv");
    EXPECT_EQ(fifo.exit_code, 2);
    EXPECT_NE(fifo.output.find("--stats fifo.csv is a device, a pipe or a socket"), std::string::npos) << fifo.output;
    EXPECT_TRUE(fs::is_fifo("fifo.csv"));
    fs::create_directory("s");
    ASSERT_EQ(test::runCli("video --style oil -i in.y4m --frames 3 -o s/%04d.png").exit_code, 0);
    const test::Outcome over = test::runCli("video --style oil -i s/%04d.png -o s/%d.png");
    EXPECT_EQ(over.exit_code, 2);
    EXPECT_NE(over.output.find("is the same file as -i s/%04d.png"), std::string::npos) << over.output;
    const test::Outcome twice = test::runCli("video --style oil -i in.y4m -o x%04d.png --save-modes x%04d.png");
    EXPECT_EQ(twice.exit_code, 2) << twice.output;
    for (const std::string pattern : {"a%d_%d.png", "%3d.png", "%0200d.png"}) {
        const test::Outcome bad = test::runCli("video --style oil -i in.y4m -o " + pattern);
        EXPECT_EQ(bad.exit_code, 2) << pattern << ": " << bad.output;
    }
    EXPECT_FALSE(fs::exists("out.y4m"));
}

TEST_F(StreamCommand, ASequenceThatCannotBeMovedIntoPlaceKeepsItsFramesAndSaysWhere) {
    fs::create_directories("d/0003.png");  // a folder where frame 3 goes
    const test::Outcome r = test::runCli("video --style oil -i in.y4m --frames 5 -o d/%04d.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(
        r.output.find("d/0003.png: could not be written: Is a directory; frames 3 to 5 are kept in d/.%04d.partial-"),
        std::string::npos)
        << r.output;
    int kept = 0;
    for (const auto& entry : fs::directory_iterator("d"))
        if (entry.path().filename().string().rfind(".%04d.partial-", 0) == 0)
            kept = static_cast<int>(std::distance(fs::directory_iterator(entry.path()), fs::directory_iterator()));
    EXPECT_EQ(kept, 3);
    EXPECT_TRUE(fs::exists("d/0001.png") && fs::exists("d/0002.png"));
}

TEST_F(StreamCommand, ProgressForScriptsComesInKeyValueBlocksBesideTheStream) {
    writeReference("video");
    const test::Outcome r =
        runPipeline(test::analogiesExe() + " video --style oil -i in.y4m -o - --progress pipe:2 2>err.log > out.y4m");
    EXPECT_EQ(stages(r), "0");
    EXPECT_EQ(contents("out.y4m"), contents("ref.y4m"));
    const std::string log = contents("err.log");
    EXPECT_TRUE(std::regex_search(log, std::regex("frame=12\nfps=[0-9.]+\nelapsed_s=[0-9.]+\ncopy=0\\.[0-9]{4}\n"
                                                  "shortcut=[0-9.]+\nfull=[0-9.]+\nframe_ms=[0-9.]+\nprogress=end\n")))
        << log;
    const test::Outcome live =
        test::runCli("live --headless --lock-step --style oil -i - -o live.y4m --progress p.txt < in.y4m");
    EXPECT_EQ(live.exit_code, 0) << live.output;
    EXPECT_TRUE(
        std::regex_search(contents("p.txt"), std::regex("frame=12\ncaptured=12\ndropped=0\n(.*\n)*progress=end\n$")))
        << contents("p.txt");

    const test::Outcome onto_frames = test::runCli("video --style oil -i in.y4m -o - --progress pipe:1");
    EXPECT_EQ(onto_frames.exit_code, 2);
    EXPECT_NE(onto_frames.output.find("--progress pipe:1: stdout carries the frames"), std::string::npos)
        << onto_frames.output;
    const test::Outcome closed = test::runCli("video --style oil -i in.y4m -o out.mkv --progress pipe:9");
    EXPECT_EQ(closed.exit_code, 2);
    EXPECT_NE(closed.output.find("descriptor 9 is not open"), std::string::npos) << closed.output;
    const test::Outcome onto_input = test::runCli("video --style oil -i in.y4m -o out.mkv --progress in.y4m");
    EXPECT_EQ(onto_input.exit_code, 2) << onto_input.output;
    const test::Outcome onto_stream =
        runPipeline(test::analogiesExe() + " video --style oil -i in.y4m -o - --progress pipe:3 3>&1 | wc -c");
    EXPECT_NE(onto_stream.output.find("--progress pipe:3 is the stream the frames go to"), std::string::npos)
        << onto_stream.output;
    ASSERT_EQ(test::runShell("mkfifo nobody").exit_code, 0);
    const test::Outcome no_reader =
        test::runCli("video --style oil -i in.y4m -o out.mkv --progress nobody", "timeout 20");
    EXPECT_EQ(no_reader.exit_code, 2) << no_reader.output;
    EXPECT_NE(no_reader.output.find("--progress nobody: a FIFO with no reader"), std::string::npos) << no_reader.output;
    EXPECT_FALSE(fs::exists("out.mkv"));
}

TEST_F(StreamCommand, ASequenceOutHoldsEveryFrameLosslesslyAndNoPartialFolder) {
    const test::Outcome ref = test::runCli("video --style oil -i in.y4m -o ref.mkv");
    ASSERT_EQ(ref.exit_code, 0) << ref.output;
    fs::create_directory("seq");
    const test::Outcome r = test::runCli("video --style oil -i in.y4m -o seq/%05d.png");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::vector<cv::Mat> video = test::decodeVideo("ref.mkv");
    ASSERT_EQ(static_cast<int>(video.size()), kFrames);
    int files = 0;
    for (const auto& entry : fs::directory_iterator("seq")) {
        ++files;
        EXPECT_TRUE(std::regex_match(entry.path().filename().string(), std::regex("000(0[1-9]|1[0-2])\\.png")))
            << entry.path();
    }
    EXPECT_EQ(files, kFrames);
    const std::vector<cv::Mat> sequence = test::decodeVideo("seq/%05d.png");
    ASSERT_EQ(sequence.size(), video.size());
    for (size_t i = 0; i < video.size(); ++i) EXPECT_EQ(cv::norm(sequence[i], video[i], cv::NORM_INF), 0.0) << i;

    // Over an older, longer sequence: the new frames replace theirs, and the rest is named.
    const test::Outcome shorter = test::runCli("video --style oil -i in.y4m --frames 4 -o seq/%05d.png");
    EXPECT_EQ(shorter.exit_code, 0);
    EXPECT_NE(shorter.output.find("8 older files match the pattern beside the 4 frames written"), std::string::npos)
        << shorter.output;
}

TEST_F(StreamCommand, AKilledSequenceLeavesAClearlyNamedPartialFolderThatTheNextRunNames) {
    // vtest.avi: far more frames than 3 s make at 320x240 (at 160x120, about as many)
    fs::create_directory("seq");
    const std::string args = "video -i " + test::dataPath("video/vtest.avi") + " --size 320x240 -o seq/%05d.png";
    test::runCli(args, "timeout -s KILL 3");
    std::vector<std::string> partial;
    for (const auto& entry : fs::directory_iterator("seq")) partial.push_back(entry.path().filename().string());
    ASSERT_EQ(partial.size(), 1u) << "only the partial folder, no frame under the pattern's names";
    EXPECT_TRUE(std::regex_match(partial[0], std::regex("\\.%05d\\.partial-[0-9]+-[a-z0-9]{6}\\.png"))) << partial[0];
    EXPECT_TRUE(fs::is_directory("seq/" + partial[0]));
    const test::Outcome next = test::runCli(args + " --frames 3");
    EXPECT_EQ(next.exit_code, 0) << next.output;
    EXPECT_NE(next.output.find(partial[0] + " was left by a run that was killed"), std::string::npos) << next.output;
    EXPECT_EQ(test::decodeVideo("seq/%05d.png").size(), 3u);

    // Interrupted (SIGINT): every finished frame goes into place, and no partial folder stays.
    fs::remove_all("seq");
    fs::create_directory("seq");
    const test::Outcome cut = test::runCli(args, "timeout --preserve-status -s INT 3");
    EXPECT_EQ(cut.exit_code, 130) << cut.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(cut.output, m, std::regex("(\\d+) frames 320x240 \\(interrupted"))) << cut.output;
    int files = 0;
    for (const auto& entry : fs::directory_iterator("seq"))
        files += entry.path().extension() == ".png" && !entry.is_directory();
    EXPECT_EQ(files, std::stoi(m[1]));
    EXPECT_EQ(std::distance(fs::directory_iterator("seq"), fs::directory_iterator()), files);
}

}  // namespace
}  // namespace analogies

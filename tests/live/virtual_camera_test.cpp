// The virtual camera (`analogies live --virtual-camera`): the frames a file or a FIFO receives,
// what a bad target says, a slow or vanished reader in process (ThreadSanitizer runs the
// Pipeline* tests, with the engine on std::threads: pipeline_test.cpp), and a real v4l2loopback
// device where ANALOGIES_V4L2_DEVICE names one.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include "support/cli_runner.hpp"
#include "support/test_data.hpp"
#include "video/live_pipeline.hpp"
#include "video/yuyv.hpp"

namespace analogies {
namespace {

const std::string kLive = "live --headless -i " + test::demoClip() + " --size 64x48 ";
const cv::Size kSize(64, 48);
const size_t kFrameBytes = 64 * 48 * 2;

std::vector<char> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

cv::Mat yuyvOf(const cv::Mat& bgr) {
    cv::Mat yuyv;
    bgrToYuyv(bgr, yuyv, 2 * static_cast<size_t>(bgr.cols));
    return yuyv;
}

void waitUntil(const std::function<bool()>& done, int max_ms = 60000) {
    for (int waited = 0; waited < max_ms && !done(); waited += 10)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

class VirtualCameraCommand : public test::TempFolderTest {};

// Lock-step: every output reaches the camera, in order, as the lossless recording holds it.
TEST_F(VirtualCameraCommand, LockStepSendsExactlyTheRecordedFramesAsYuyv) {
    const std::string camera = path("camera.yuyv");
    std::ofstream(camera).close();
    const test::Outcome r =
        test::runCli(kLive + "--lock-step --frames 10 --virtual-camera " + camera + " --record " + path("out.mkv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("virtual camera " + camera + ": 10 frames, 0 dropped"), std::string::npos) << r.output;
    const std::vector<cv::Mat> recorded = test::decodeVideo(path("out.mkv"));
    ASSERT_EQ(recorded.size(), 10u);
    const std::vector<char> bytes = readBytes(camera);
    ASSERT_EQ(bytes.size(), 10 * kFrameBytes);
    for (size_t i = 0; i < recorded.size(); ++i)
        EXPECT_EQ(std::memcmp(bytes.data() + i * kFrameBytes, yuyvOf(recorded[i]).data, kFrameBytes), 0)
            << "frame " << i;
}

TEST_F(VirtualCameraCommand, BadTargetsAreOneLineErrors) {
    struct Case {
        std::string target, message;
        int exit_code;
    };
    ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
    const std::vector<Case> cases = {
        {"''", "--virtual-camera takes a device path", 2},
        {path("none"), path("none") + ": no such device or file (is v4l2loopback loaded? see README)", 2},
        {dir_.string(), dir_.string() + ": is a folder, not a device", 2},
        {path("out.mkv"), "is the same file as", 2},
        {"/dev/stdout", "/dev/stdout: is this run's stdout, which its messages share", 2},
        {"/dev/null", "/dev/null: not a V4L2 output device (is v4l2loopback loaded? see README)", 1},
        {path("fifo"), path("fifo") + ": a FIFO with no reader (start the reader first)", 1},
    };
    std::ofstream(path("out.mkv")).close();
    for (const Case& c : cases) {
        const test::Outcome r =
            test::runCli(kLive + "--frames 3 --record " + path("out.mkv") + " --virtual-camera " + c.target);
        EXPECT_EQ(r.exit_code, c.exit_code) << c.target << "\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.target << "\n" << r.output;
    }
}

// The reader goes after two frames: the run ends with that said (exit 1), its recording kept.
TEST_F(VirtualCameraCommand, AReaderThatClosesThePipeEndsTheRunWithThatSaid) {
    const std::string fifo = path("fifo");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const std::string reader = "(head -c " + std::to_string(2 * kFrameBytes) + " " + fifo + " > /dev/null &); ";
    const test::Outcome r = test::runShell(reader + ANALOGIES_EXE + " " + kLive + "--frames 300 --record " +
                                           path("rec.mkv") + " --virtual-camera " + fifo);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(fifo + ": the reader closed the pipe; the virtual camera was stopped after "),
              std::string::npos)
        << r.output;
    EXPECT_GT(test::decodeVideo(path("rec.mkv")).size(), 1u);
}

// A FIFO that the test holds open for reading and never reads, and a pipeline sending to it.
class PipelineVirtualCamera : public test::TempFolderTest {
protected:
    void SetUp() override {
        test::TempFolderTest::SetUp();
        fifo_ = path("fifo");
        ASSERT_EQ(::mkfifo(fifo_.c_str(), 0600), 0);
        reader_ = ::open(fifo_.c_str(), O_RDONLY | O_NONBLOCK);
        ASSERT_GE(reader_, 0);
    }
    void TearDown() override {
        closeReader();
        test::TempFolderTest::TearDown();
    }
    void closeReader() {
        if (reader_ >= 0) ::close(reader_);
        reader_ = -1;
    }
    // The bundled clip looping, read as fast as it is taken.
    std::unique_ptr<LivePipeline> pipelineToFifo(bool lock_step) {
        SourceSpec spec;
        spec.file = test::demoClip();
        spec.paced = false;
        const test::StyleImages style = test::bundledStyle();
        auto pipeline = std::make_unique<LivePipeline>(spec, style.a, style.a_prime, TemporalParams(),
                                                       PipelineOptions{kSize, lock_step});
        pipeline->startVirtualCamera(fifo_);
        return pipeline;
    }

    std::string fifo_;
    int reader_ = -1;
};

// A reader that holds the FIFO open and reads nothing, the pipe shrunk to one page: the first
// frame does not fit, the camera drops the frames after it while synthesis goes on, and stop()
// gives the first up instead of hanging.
TEST_F(PipelineVirtualCamera, AReaderThatTakesNothingDropsFramesWithoutStallingSynthesis) {
    ASSERT_GE(::fcntl(reader_, F_SETPIPE_SZ, 4096), 0);
    const std::unique_ptr<LivePipeline> pipeline = pipelineToFifo(false);
    pipeline->start();
    waitUntil([&] { return pipeline->stats().synthesised >= 6; });
    const auto stop_start = std::chrono::steady_clock::now();
    pipeline->stop();
    const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - stop_start).count();
    const LiveStats s = pipeline->stats();
    EXPECT_GE(s.synthesised, 6);
    EXPECT_EQ(s.virtual_camera_written, 0);
    EXPECT_GE(s.virtual_camera_dropped, 3);
    EXPECT_EQ(s.virtual_camera_path, fifo_);
    EXPECT_TRUE(s.error.empty()) << s.error;
    EXPECT_LT(stop_s, 5.0);
}

TEST_F(PipelineVirtualCamera, ATargetThatFailsIsSaidAndSynthesisGoesOn) {
    const std::unique_ptr<LivePipeline> pipeline = pipelineToFifo(true);
    closeReader();  // before the first frame: its write fails with EPIPE
    pipeline->start();
    waitUntil([&] { return !pipeline->stats().error.empty(); });
    const long at_failure = pipeline->stats().synthesised;
    waitUntil([&] { return pipeline->stats().synthesised >= at_failure + 3; });
    pipeline->stop();
    const LiveStats s = pipeline->stats();
    EXPECT_EQ(s.error, fifo_ + ": the reader closed the pipe; the virtual camera was stopped after 0 frames");
    EXPECT_GE(s.synthesised, at_failure + 3) << "lock-step synthesis waits for no camera that has failed";
    EXPECT_EQ(s.virtual_camera_written, 0);
}

// Where ANALOGIES_V4L2_DEVICE names a v4l2loopback device: what OpenCV reads from it (CAP_V4L2,
// as a browser or OBS would) is the recording's frames, through YUYV.
TEST_F(VirtualCameraCommand, AV4l2LoopbackDeviceShowsTheRecordedFrames) {
    const char* device = std::getenv("ANALOGIES_V4L2_DEVICE");
    if (!device || !*device) GTEST_SKIP() << "ANALOGIES_V4L2_DEVICE not set: no v4l2loopback device to test against";
    const std::string log = path("live.log");
    std::thread live([&] {
        test::runShell(std::string(ANALOGIES_EXE) + " live --headless -i " + test::demoClip() +
                       " --size 160x120 --seconds 5" + " --record " + path("rec.mkv") + " --virtual-camera " + device +
                       " > " + log + " 2>&1; echo \"exit $?\" >> " + log);
    });
    // A reader that opened the device before the writer set its format would fix another one.
    waitUntil([&] { return readBytes(log).size() > 0; }, 10000);
    cv::VideoCapture capture(device, cv::CAP_V4L2);
    std::vector<cv::Mat> shown;
    cv::Mat frame;
    while (capture.isOpened() && shown.size() < 10 && capture.read(frame)) shown.push_back(frame.clone());
    capture.release();
    live.join();
    const std::vector<char> output = readBytes(log);
    const std::string text(output.begin(), output.end());
    ASSERT_NE(text.find("exit 0"), std::string::npos) << text;
    ASSERT_GE(shown.size(), 5u) << text;
    std::vector<cv::Mat> expected;
    for (const cv::Mat& recorded : test::decodeVideo(path("rec.mkv"))) {
        cv::Mat bgr;
        cv::cvtColor(yuyvOf(recorded).reshape(2), bgr, cv::COLOR_YUV2BGR_YUYV);
        expected.push_back(bgr);
    }
    for (size_t i = 0; i < shown.size(); ++i) {
        double nearest = 1e9;
        for (const cv::Mat& e : expected)
            if (e.size() == shown[i].size()) nearest = std::min(nearest, cv::norm(e, shown[i], cv::NORM_INF));
        EXPECT_LE(nearest, 1.0) << "frame " << i << " read from " << device << " is none of the recording's";
    }
}

}  // namespace
}  // namespace analogies

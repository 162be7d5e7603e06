// y4m streams: the header, the colour conversion both ways, and reading and writing over real
// pipes (a stalled one, one that ends inside a frame, one whose reader has gone).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <opencv2/imgproc.hpp>
#include <thread>
#include <unistd.h>

#include "io/image_io.hpp"
#include "io/y4m.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

struct Pipe {
    int read_end = -1, write_end = -1;
    Pipe() {
        int fds[2];
        EXPECT_EQ(pipe(fds), 0);
        read_end = fds[0];
        write_end = fds[1];
    }
    ~Pipe() {
        closeWrite();
        if (read_end >= 0) close(read_end);
    }
    void closeWrite() {
        if (write_end >= 0) close(write_end);
        write_end = -1;
    }
    void put(const std::string& bytes) { ASSERT_EQ(write(write_end, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size())); }
};

// A colour image with gentle gradients (chroma subsampling keeps it within a few levels).
cv::Mat blurredNoise(cv::Size size) {
    cv::Mat image;
    cv::merge(std::vector<cv::Mat>{test::randomTexture(size, 7), test::randomTexture(size, 8), test::randomTexture(size, 9)},
              image);
    cv::GaussianBlur(image, image, {0, 0}, 3.0);
    return image;
}

double maxDifference(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }

TEST(Y4mHeader, ReadsWhatFfmpegWritesAndRefusesWhatItCannotRead) {
    const Y4mHeader h = parseY4mHeader("YUV4MPEG2 W320 H240 F30000:1001 Ip A1:1 C420jpeg XYSCSS=420JPEG", "in");
    EXPECT_EQ(h.size, cv::Size(320, 240));
    EXPECT_NEAR(h.fps(), 29.97, 0.01);
    EXPECT_EQ(h.chroma, Y4mChroma::C420);
    EXPECT_FALSE(h.full_range);
    EXPECT_EQ(h.frameBytes(), 320u * 240u * 3u / 2u);
    EXPECT_TRUE(parseY4mHeader("YUV4MPEG2 W64 H48 F25:1 C422 XCOLORRANGE=FULL", "in").full_range);
    EXPECT_EQ(parseY4mHeader("YUV4MPEG2 W5 H3 C420", "in").frameBytes(), 15u + 2u * 3u * 2u);  // chroma rounds up
    EXPECT_EQ(parseY4mHeader(formatY4mHeader(h), "in").fps_den, 1001);

    auto problem = [](const std::string& line) {
        try {
            parseY4mHeader(line, "clip.y4m");
        } catch (const IoError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(problem("RIFF W64 H48").find("clip.y4m: not a y4m stream"), std::string::npos);
    EXPECT_NE(problem("YUV4MPEG2 W64 H48 It").find("interlaced"), std::string::npos);
    EXPECT_NE(problem("YUV4MPEG2 W64 H48 C420p10").find("C420p10 is not read"), std::string::npos);
    EXPECT_NE(problem("YUV4MPEG2 W64 H48 C444alpha").find("C444alpha"), std::string::npos);
    EXPECT_NE(problem("YUV4MPEG2 W64").find("no frame size"), std::string::npos);
    EXPECT_NE(problem("YUV4MPEG2 W-3 H48").find("bad frame width"), std::string::npos);
    EXPECT_NE(problem("YUV4MPEG2 W64 H48 Fx:1").find("bad frame rate"), std::string::npos);
}

TEST(Y4mHeader, KeepsTheRateAndTheChromaSitingExactly) {
    for (const std::string siting : {"C420jpeg", "C420mpeg2", "C420paldv", "C420"}) {
        const std::string line = "YUV4MPEG2 W64 H48 F30000:1001 Ip A1:1 " + siting + " XCOLORRANGE=LIMITED";
        EXPECT_EQ(formatY4mHeader(parseY4mHeader(line, "in")), line + "\n");
    }
    const Y4mHeader odd = parseY4mHeader("YUV4MPEG2 W64 H48 F1000000:33367 C420mpeg2", "in");
    EXPECT_NE(formatY4mHeader(odd).find(" F1000000:33367 "), std::string::npos) << formatY4mHeader(odd);
    Pipe p;
    Y4mWriter out(p.write_end, "stdout", odd);
    out.write(blurredNoise(odd.size));
    p.closeWrite();
    Y4mReader in(p.read_end, "stdin");
    EXPECT_EQ(in.header().fps_num, 1000000);
    EXPECT_EQ(in.header().fps_den, 33367);
    EXPECT_EQ(in.header().siting, Y4mSiting::Mpeg2);
}

TEST(Y4mColour, RoundTripsWithinRoundingAndMatchesOpenCvsI420) {
    const cv::Mat image = blurredNoise({64, 48});
    for (Y4mChroma chroma : {Y4mChroma::C420, Y4mChroma::C422, Y4mChroma::C444})
        for (bool full_range : {false, true}) {
            Y4mHeader h;
            h.size = image.size();
            h.chroma = chroma;
            h.full_range = full_range;
            std::string planes;
            bgrToY4m(h, image, planes);
            ASSERT_EQ(planes.size(), h.frameBytes());
            const cv::Mat back = y4mToBgr(h, reinterpret_cast<const unsigned char*>(planes.data()));
            EXPECT_LE(maxDifference(back, image), chroma == Y4mChroma::C444 ? 2.0 : 12.0)
                << "chroma " << static_cast<int>(chroma) << " full range " << full_range;
        }
    // Studio-range 4:2:0 is what OpenCV's I420 conversion (and ffmpeg's yuv420p) means.
    Y4mHeader h;
    h.size = image.size();
    std::string planes;
    bgrToY4m(h, image, planes);
    cv::Mat i420(h.size.height * 3 / 2, h.size.width, CV_8UC1, planes.data()), opencv;
    cv::cvtColor(i420, opencv, cv::COLOR_YUV2BGR_I420);
    EXPECT_LE(maxDifference(opencv, image), 12.0);
}

TEST(Y4mStream, FramesThroughAPipeArriveWhole) {
    const cv::Mat a = blurredNoise({32, 24}), b = 255 - blurredNoise({32, 24});
    Pipe pipe;
    Y4mHeader h;
    h.size = a.size();
    h.chroma = Y4mChroma::C444;
    std::thread writer([&] {
        Y4mWriter out(pipe.write_end, "pipe", h);
        out.write(a);
        out.write(b);
        pipe.closeWrite();
    });
    Y4mReader in(pipe.read_end, "pipe");
    cv::Mat first, second, none;
    ASSERT_TRUE(in.read(first));
    ASSERT_TRUE(in.read(second));
    EXPECT_FALSE(in.read(none));
    writer.join();
    EXPECT_EQ(in.header().size, a.size());
    EXPECT_LE(maxDifference(first, a), 2.0);
    EXPECT_LE(maxDifference(second, b), 2.0);
}

TEST(Y4mStream, AStreamThatEndsInsideAFrameSaysSo) {
    Pipe pipe;
    pipe.put("YUV4MPEG2 W8 H8 F25:1 C420jpeg\nFRAME\n" + std::string(50, '\x80'));
    pipe.closeWrite();
    Y4mReader in(pipe.read_end, "stdin");
    cv::Mat frame;
    try {
        in.read(frame);
        FAIL() << "a cut frame was read";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("stdin: the stream ends inside frame 1 (after 0 whole frames) (50 of 96 bytes)"), std::string::npos)
            << e.what();
    }
}

TEST(Y4mStream, AStopRequestEndsTheWaitOnASilentPipe) {
    Pipe pipe;
    pipe.put("YUV4MPEG2 W8 H8 F25:1 C420jpeg\n");  // and then nothing, with the writer still open
    std::atomic<bool> stop{false};
    Y4mReader in(pipe.read_end, "stdin", [&] { return stop.load(); });
    std::thread stopper([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        stop = true;
    });
    const auto start = std::chrono::steady_clock::now();
    cv::Mat frame;
    EXPECT_FALSE(in.read(frame));
    stopper.join();
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(Y4mStream, AReaderThatGoesAwayIsABrokenPipe) {
    signal(SIGPIPE, SIG_IGN);  // as the command line does
    Pipe pipe;
    close(pipe.read_end);
    pipe.read_end = -1;
    Y4mHeader h;
    h.size = {16, 16};
    Y4mWriter out(pipe.write_end, "stdout", h);
    EXPECT_THROW(out.write(blurredNoise(h.size)), BrokenPipeError);
}

TEST(Y4mStream, ADamagedFrameLineIsNamed) {
    Pipe pipe;
    pipe.put("YUV4MPEG2 W2 H2 C444\nFRAME\n" + std::string(12, '\x80') + "FRAMX\n");
    pipe.closeWrite();
    Y4mReader in(pipe.read_end, "in.y4m");
    cv::Mat frame;
    ASSERT_TRUE(in.read(frame));
    EXPECT_THROW(in.read(frame), IoError);
}

}  // namespace
}  // namespace analogies

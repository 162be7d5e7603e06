// The live window under Xvfb, driven the way a user drives it (xdotool keys).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <sstream>

#include "eval/metrics.hpp"
#include "support/cli_runner.hpp"

namespace analogies {
namespace {

const std::string kClip = std::string(ANALOGIES_SOURCE_DIR) + "/recordings/demo.mp4";

class LiveWindowTest : public test::TempFolderTest {};

TEST_F(LiveWindowTest, RendersScreenshotsTakesAKeyChangeAndExitsOnEscape) {
    const std::string log = path("log.txt");
    // The app runs in the background; the script waits for its screenshot, lowers eps2 with '['
    // (as the UI's key does), waits for a frame made with it, then presses Escape and times the exit.
    // Under AddressSanitizer the GL driver (Mesa, loaded at run time) leaks a few bytes at exit,
    // so leak checking is off for the windowed process; the headless tests keep it on.
    const std::string script =
        "ASAN_OPTIONS=detect_leaks=0 " + std::string(ANALOGIES_EXE) + " live -i " + kClip + " --size 80x60 --seconds 90 --screenshot-after 5 --screenshot " +
        path("shot.png") + " > " + log + " 2>&1 & pid=$!; "
        "for i in $(seq 1 600); do grep -q '^screenshot' " + log + " && break; sleep 0.1; done; "
        "wid=$(xdotool search --sync --name 'analogies live' | head -n 1); "
        "xdotool windowfocus --sync $wid; xdotool key --delay 100 bracketleft; "
        "for i in $(seq 1 600); do grep -q 'uses settings 1' " + log + " && break; sleep 0.1; done; "
        "start=$(date +%s%N); xdotool key --delay 100 Escape; "
        "( sleep 20; kill -9 $pid 2>/dev/null ) & watchdog=$!; wait $pid; code=$?; kill $watchdog 2>/dev/null; "
        "echo \"exit $code after $(( ($(date +%s%N) - start) / 1000000 )) ms\" >> " + log;
    std::ofstream(path("drive.sh")) << script << "\n";
    const test::Outcome r = test::runShell("xvfb-run -a -s '-screen 0 1280x800x24' sh " + path("drive.sh"));
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    const std::string out = text.str();
    std::printf("%s%s", r.output.c_str(), out.c_str());

    std::smatch m;
    ASSERT_TRUE(std::regex_search(out, m, std::regex("output panel at (\\d+),(\\d+) (\\d+)x(\\d+), frame (\\d+)"))) << out;
    const cv::Rect panel(std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]));
    const cv::Mat shot = cv::imread(path("shot.png")), frame = cv::imread(path("shot-output.png"));
    ASSERT_FALSE(shot.empty());
    ASSERT_FALSE(frame.empty());
    cv::Mat shown;
    cv::resize(shot(panel), shown, frame.size(), 0, 0, cv::INTER_AREA);
    const double psnr = psnrLuma(shown, frame);
    std::printf("output panel vs the synthesizer's frame: %.1f dB\n", psnr);
    EXPECT_GT(psnr, 30.0);

    EXPECT_NE(out.find("settings 1: eps1 0.30 eps2 0.75"), std::string::npos) << out;
    ASSERT_TRUE(std::regex_search(out, m, std::regex("frame (\\d+) uses settings 1"))) << out;
    ASSERT_TRUE(std::regex_search(out, m, std::regex("exit (\\d+) after (\\d+) ms"))) << out;
    EXPECT_EQ(std::stoi(m[1]), 0) << out;
    EXPECT_LT(std::stoi(m[2]), 5000) << out;
}

}  // namespace
}  // namespace analogies

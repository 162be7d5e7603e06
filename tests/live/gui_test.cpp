// The live window under Xvfb, driven the way a user drives it (xdotool keys).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

#include "engine/settings.hpp"
#include "eval/metrics.hpp"
#include "io/mode_map.hpp"
#include "support/cli_runner.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

namespace fs = std::filesystem;

const std::string kStyles = std::string(ANALOGIES_SOURCE_DIR) + "/styles";

// Pieces of the shell script that drives the window; its output goes to `log`. Under
// AddressSanitizer the GL driver (Mesa, loaded at run time) leaks a few bytes at exit, so leak
// checking is off for the windowed process; the headless tests keep it on.
std::string launch(const std::string& env, const std::string& args, const std::string& log) {
    return env + " ASAN_OPTIONS=detect_leaks=0 " + std::string(ANALOGIES_EXE) + " live -i " + test::demoClip() +
           " --size 80x60 --seconds 90 " + args + " > " + log + " 2>&1 & pid=$!; ";
}
std::string waitFor(const std::string& pattern, const std::string& log) {
    return "for i in $(seq 1 600); do grep -q \"" + pattern + "\" " + log + " && break; sleep 0.1; done; ";
}
const std::string kFocus =
    "wid=$(xdotool search --sync --name 'analogies live' | head -n 1); xdotool windowfocus --sync $wid; ";
std::string press(const std::string& key) { return "xdotool key --delay 100 " + key + "; "; }
// Clicks the middle of the Styles panel's save button where the last screenshot line saw it.
std::string clickSaveSettings(const std::string& log) {
    return "set -- $(sed -n 's/.*save settings button at \\([0-9]*\\),\\([0-9]*\\) \\([0-9]*\\)x\\([0-9]*\\)$/\\1 \\2 "
           "\\3 \\4/p' " +
           log + " | tail -n 1); xdotool mousemove --sync --window $wid $(($1 + $3 / 2)) $(($2 + $4 / 2)) click 1; ";
}
// Waits for a frame made with the settings of the last "settings N:" line.
std::string waitForNewestSettings(const std::string& log) {
    return "serial=$(sed -n 's/^settings \\([0-9]*\\):.*/\\1/p' " + log + " | tail -n 1); " +
           waitFor("uses settings $serial\\b", log);
}
// Presses Escape and notes the exit code and how long the exit took.
std::string quit(const std::string& log) {
    return "start=$(date +%s%N); xdotool key --delay 100 Escape; "
           // The watchdog holds none of the script's output, and its sleep goes with it: the test's
           // pipe closes as soon as the window has.
           "( sleep 20; kill -9 $pid ) >/dev/null 2>&1 & watchdog=$!; wait $pid; code=$?; "
           "pkill -P $watchdog; kill $watchdog 2>/dev/null; "
           "echo \"exit $code after $(( ($(date +%s%N) - start) / 1000000 )) ms\" >> " +
           log;
}

// A drag source speaking XDND, the protocol GLFW's drop callback listens to (xdotool has no drag
// and drop): `xdnd-drop WINDOW URI...` drops the URIs on the window and waits for it to finish.
const char* const kXdndSource = R"(
#include <X11/Xlib.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
static Display* d;
static Window source, target;
static Atom atom(const char* name) { return XInternAtom(d, name, False); }
static void message(const char* type, long l1, long l2, long l3, long l4) {
    XEvent e;
    memset(&e, 0, sizeof e);
    e.xclient.type = ClientMessage;
    e.xclient.window = target;
    e.xclient.message_type = atom(type);
    e.xclient.format = 32;
    e.xclient.data.l[0] = source;
    e.xclient.data.l[1] = l1;
    e.xclient.data.l[2] = l2;
    e.xclient.data.l[3] = l3;
    e.xclient.data.l[4] = l4;
    XSendEvent(d, target, False, NoEventMask, &e);
    XFlush(d);
}
int main(int argc, char** argv) {
    char uris[8192] = "";
    for (int i = 2; i < argc; ++i) strcat(strcat(uris, argv[i]), "\r\n");
    d = XOpenDisplay(NULL);
    target = strtoul(argv[1], 0, 0);
    source = XCreateSimpleWindow(d, DefaultRootWindow(d), 0, 0, 1, 1, 0, 0, 0);
    XSetSelectionOwner(d, atom("XdndSelection"), source, CurrentTime);
    message("XdndEnter", 5L << 24, atom("text/uri-list"), 0, 0);
    message("XdndPosition", 0, (100L << 16) | 100, CurrentTime, atom("XdndActionCopy"));
    for (time_t start = time(0); time(0) - start < 10;) {
        if (!XPending(d)) {
            struct timespec pause = {0, 10000000};
            nanosleep(&pause, 0);
            continue;
        }
        XEvent e;
        XNextEvent(d, &e);
        if (e.type == ClientMessage && e.xclient.message_type == atom("XdndStatus")) {
            message("XdndDrop", 0, CurrentTime, 0, 0);
        } else if (e.type == SelectionRequest) {
            XSelectionRequestEvent* r = &e.xselectionrequest;
            XChangeProperty(d, r->requestor, r->property, r->target, 8, PropModeReplace, (unsigned char*)uris, strlen(uris));
            XEvent n;
            memset(&n, 0, sizeof n);
            n.xselection.type = SelectionNotify;
            n.xselection.requestor = r->requestor;
            n.xselection.selection = r->selection;
            n.xselection.target = r->target;
            n.xselection.property = r->property;
            n.xselection.time = r->time;
            XSendEvent(d, r->requestor, False, NoEventMask, &n);
            XFlush(d);
        } else if (e.type == ClientMessage && e.xclient.message_type == atom("XdndFinished")) {
            return 0;
        }
    }
    return 1;
}
)";

class LiveWindowTest : public test::TempFolderTest {
protected:
    // Runs the script in the test's folder under Xvfb; returns the log (printed).
    std::string drive(const std::string& script) {
        std::ofstream(path("drive.sh")) << "cd " << dir_.string() << "\n" << script << "\n";
        const test::Outcome r = test::runShell("sh " + std::string(ANALOGIES_SOURCE_DIR) +
                                               "/tests/support/xvfb_run.sh sh " + path("drive.sh"));
        std::ifstream in(path("log.txt"));
        std::stringstream text;
        text << in.rdbuf();
        std::printf("%s%s", r.output.c_str(), text.str().c_str());
        return text.str();
    }
};

// `text` as a regular expression that matches it alone.
std::string literal(const std::string& text) {
    return std::regex_replace(text, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
}

void expectCleanExit(const std::string& out) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(out, m, std::regex("exit (\\d+) after (\\d+) ms"))) << out;
    EXPECT_EQ(std::stoi(m[1]), 0) << out;
    EXPECT_LT(std::stoi(m[2]), 5000) << out;
}

// The settings serial that the line `style N: ...` switched to, and that a frame then used.
void expectStyleTakesEffect(const std::string& out, const std::string& style_line) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(out, m, std::regex("settings (\\d+): [^\\n]*\\n" + style_line))) << out;
    EXPECT_TRUE(std::regex_search(out, std::regex("frame \\d+ uses settings " + m[1].str() + "\\b"))) << out;
}

// The share of a panel's pixels that are a mix, by `overlay`, of the frame's own pixel and one
// colour of the search modes' palette.
double shareTintedByAMode(const cv::Mat& shown, const cv::Mat& frame, double overlay) {
    int tinted = 0;
    for (int y = 0; y < frame.rows; ++y)
        for (int x = 0; x < frame.cols; ++x) {
            const cv::Vec3d tint =
                (cv::Vec3d(shown.at<cv::Vec3b>(y, x)) - (1.0 - overlay) * cv::Vec3d(frame.at<cv::Vec3b>(y, x))) /
                overlay;
            tinted += std::any_of(kPixelModeColoursBgr.begin(), kPixelModeColoursBgr.end(), [&](const cv::Vec3b& c) {
                return cv::norm(tint - cv::Vec3d(c), cv::NORM_INF) < 24.0;
            });
        }
    return static_cast<double>(tinted) / frame.total();
}

// The share of aligned 2x2 blocks whose four pixels are one colour: 1 for a frame drawn at twice
// its size with nearest-neighbour filtering.
double shareOfRepeatedBlocks(const cv::Mat& image) {
    int repeated = 0, blocks = 0;
    for (int y = 0; y + 1 < image.rows; y += 2)
        for (int x = 0; x + 1 < image.cols; x += 2, ++blocks) {
            const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
            repeated += p == image.at<cv::Vec3b>(y, x + 1) && p == image.at<cv::Vec3b>(y + 1, x) &&
                        p == image.at<cv::Vec3b>(y + 1, x + 1);
        }
    return static_cast<double>(repeated) / blocks;
}

TEST_F(LiveWindowTest, RendersScreenshotsTakesAKeyChangeShowsTheModesAndExitsOnEscape) {
    const std::string log = path("log.txt");
    // The script waits for the screenshot, lowers eps2 with '[' (as the UI's key does), waits for
    // a frame made with it, shows the search modes (m) and takes a screenshot of them (s), then
    // presses Escape and times the exit.
    const std::string out =
        drive(launch("", "--screenshot-after 5 --screenshot " + path("shot.png"), log) + waitFor("^screenshot", log) +
              kFocus + press("bracketleft") + waitFor("uses settings 1", log) + press("m") + press("s") +
              waitFor("^screenshot analogies-screenshot.png", log) + quit(log));

    std::smatch m;
    ASSERT_TRUE(std::regex_search(out, m, std::regex("output panel at (\\d+),(\\d+) (\\d+)x(\\d+), frame (\\d+)")))
        << out;
    const cv::Rect panel(std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]));
    // The panel as drawn, at the frame's size.
    const auto shownAt = [&](const std::string& shot_path, cv::Size size) {
        const cv::Mat shot = cv::imread(shot_path);
        cv::Mat shown;
        if (!shot.empty()) cv::resize(shot(panel), shown, size, 0, 0, cv::INTER_AREA);
        return shown;
    };
    const cv::Mat frame = cv::imread(path("shot-output.png"));
    ASSERT_FALSE(frame.empty());
    const cv::Mat shown = shownAt(path("shot.png"), frame.size());
    ASSERT_FALSE(shown.empty());
    // The panel (twice the working size) is the output with the painting's detail, as the CPU
    // makes it for files, and no pixel of the working size drawn as a 2x2 block.
    const double psnr = psnrLuma(shown, frame), repeated = shareOfRepeatedBlocks(shown);
    std::printf("output panel vs the synthesizer's frame with its detail: %.1f dB; repeated 2x2 blocks %.3f\n", psnr,
                repeated);
    EXPECT_EQ(frame.size(), panel.size());
    EXPECT_GT(psnr, 30.0);
    EXPECT_LT(repeated, 0.2);

    // With the modes shown, each pixel is its frame's pixel tinted by its mode's colour (the
    // window's overlay is 0.6): the palette the shader was given is the files' palette.
    const cv::Mat modes_frame = cv::imread(path("analogies-screenshot-output.png"));
    ASSERT_FALSE(modes_frame.empty());
    const cv::Mat modes_shown = shownAt(path("analogies-screenshot.png"), modes_frame.size());
    ASSERT_FALSE(modes_shown.empty());
    const double plain_share = shareTintedByAMode(shown, frame, 0.6);
    const double modes_share = shareTintedByAMode(modes_shown, modes_frame, 0.6);
    std::printf("pixels tinted by a mode's colour: %.3f shown plain, %.3f with the modes\n", plain_share, modes_share);
    EXPECT_GT(modes_share, 0.9);
    EXPECT_LT(plain_share, 0.5);

    EXPECT_TRUE(std::regex_search(out, std::regex("settings 1:.* eps1 0.3 eps2 0.75 "))) << out;
    ASSERT_TRUE(std::regex_search(out, m, std::regex("frame (\\d+) uses settings 1"))) << out;
    expectCleanExit(out);
}

TEST_F(LiveWindowTest, NumberKeySwitchesToTheGallerysSecondStyle) {
    // The gallery lists the bundled styles by name: it starts on the first, key 2 picks the second.
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(kStyles))
        if (fs::exists(entry.path() / "A.png") && fs::exists(entry.path() / "Ap.png"))
            names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    ASSERT_GE(names.size(), 2u);
    const std::string log = path("log.txt");
    const std::string out =
        drive(launch("", "--style " + names[0] + " --screenshot-after 3 --screenshot " + path("shot.png"), log) +
              waitFor("^screenshot", log) + kFocus + press("2") + waitFor("^style 2: ", log) +
              waitForNewestSettings(log) + quit(log));
    expectStyleTakesEffect(out, "style 2: " + literal(names[1] + " (" + kStyles + "/" + names[1] + ")"));
    expectCleanExit(out);
}

TEST_F(LiveWindowTest, AMalformedStyleIsSaidAndTheOthersStillSwitch) {
    // A styles root of oil, pastel and, between them, a style whose style.ini has a bad line.
    const fs::path root = dir_ / "styles";
    fs::create_directories(root / "broken");
    fs::create_directory_symlink(kStyles + "/oil", root / "oil");
    fs::create_directory_symlink(kStyles + "/pastel", root / "pastel");
    fs::copy_file(kStyles + "/pastel/A.png", root / "broken/A.png");
    fs::copy_file(kStyles + "/pastel/Ap.png", root / "broken/Ap.png");
    std::ofstream(root / "broken/style.ini") << "kappa = 3\nthis line has no equals sign\n";

    const std::string log = path("log.txt");
    const std::string env = "ANALOGIES_STYLES=" + root.string();
    // Oil at the start, pastel (2), a screenshot of it (s), oil again (1).
    const std::string out = drive(launch(env, "--screenshot-after 3 --screenshot " + path("shot.png"), log) +
                                  waitFor("^screenshot", log) + kFocus + press("2") + waitFor("^style 2: ", log) +
                                  waitForNewestSettings(log) + press("s") + waitFor("analogies-screenshot.png", log) +
                                  press("1") + waitFor("^style 1: ", log) + waitForNewestSettings(log) + quit(log));
    EXPECT_NE(out.find((root / "broken/style.ini").string() + ":2: "), std::string::npos) << out;
    EXPECT_EQ(out.find("broken ("), std::string::npos) << out;
    expectStyleTakesEffect(out, "style 2: pastel \\(" + literal(root.string() + "/pastel") + "\\)");
    expectStyleTakesEffect(out, "style 1: oil \\(" + literal(root.string() + "/oil") + "\\)");
    expectCleanExit(out);

    // Oil's frame and pastel's, of one clip a moment apart: the styles' colours set them apart.
    const cv::Mat oil = cv::imread(path("shot-output.png")),
                  pastel = cv::imread(path("analogies-screenshot-output.png"));
    ASSERT_FALSE(oil.empty());
    ASSERT_FALSE(pastel.empty());
    const double psnr = psnrLuma(oil, pastel);
    std::printf("oil's frame vs pastel's: %.1f dB\n", psnr);
    EXPECT_LT(psnr, 20.0);
}

TEST_F(LiveWindowTest, ADroppedPaintingBecomesAStyleTwoFilesAPairAndSettingsAreSaved) {
    std::ofstream(path("xdnd-drop.c")) << kXdndSource;
    const std::string drop = path("xdnd-drop");
    if (test::runShell("cc -o " + drop + " " + path("xdnd-drop.c") + " -lX11").exit_code != 0)
        GTEST_SKIP() << "no C compiler or Xlib headers for the XDND drag source";
    cv::Mat painting;
    cv::resize(cv::imread(kStyles + "/oil/Ap.png"), painting, cv::Size(1200, 900), 0, 0, cv::INTER_CUBIC);
    ASSERT_TRUE(cv::imwrite(path("wheat.png"), painting));
    std::ofstream(path("notes.txt")) << "not an image\n";

    const std::string log = path("log.txt");
    const std::string uri = "file://" + dir_.string() + "/";
    auto dropOn = [&](const std::string& uris) { return drop + " $wid " + uris + "; "; };
    // A painting twice (wheat, then wheat-2), eps2 raised and saved to wheat-2 with the Styles
    // panel's button (the motion search the window was started with is saved too), a pair (A and A' at once), a file
    // that is no image, then key 1.
    const std::string out =
        drive(launch("", "--motion full --screenshot-after 3 --screenshot " + path("shot.png"), log) +
              waitFor("^screenshot", log) + kFocus + dropOn(uri + "wheat.png") + waitFor("^style [0-9]*: wheat ", log) +
              waitForNewestSettings(log) + dropOn(uri + "wheat.png") + waitFor("^style [0-9]*: wheat-2 ", log) +
              waitForNewestSettings(log) + press("bracketright") + waitForNewestSettings(log) + press("s") +
              waitFor("^screenshot analogies-screenshot.png", log) + clickSaveSettings(log) +
              waitFor("^saved these settings to ", log) +
              dropOn("file://" + kStyles + "/pastel/A.png file://" + kStyles + "/pastel/Ap.png") +
              waitFor("^style: ", log) + dropOn(uri + "notes.txt") + waitFor("notes.txt: ", log) + press("1") +
              waitFor("^style 1: ", log) + waitForNewestSettings(log) + quit(log));

    expectStyleTakesEffect(out, "style \\d+: wheat \\(analogies-styles/wheat\\)");
    // The painting is made into a style off the window's thread: the window drew frames meanwhile.
    std::smatch job;
    ASSERT_TRUE(
        std::regex_search(out, job, std::regex("style made from \\S*wheat.png in \\d+ ms, (\\d+) frames drawn")))
        << out;
    EXPECT_GT(std::stol(job[1]), 0) << out;
    expectStyleTakesEffect(out, "style \\d+: wheat-2 \\(analogies-styles/wheat-2\\)");
    const fs::path made = dir_ / "analogies-styles/wheat";
    for (const char* file : {"A.png", "Ap.png", "thumb.png", "style.ini", "NOTICE.md"})
        EXPECT_TRUE(fs::exists(made / file)) << file;
    EXPECT_EQ(cv::imread((made / "Ap.png").string()).size(), cv::Size(800, 600));
    EXPECT_EQ(cv::imread((made / "A.png").string()).size(), cv::Size(800, 600));

    std::ifstream saved(dir_ / "analogies-styles/wheat-2/style.ini");
    std::stringstream ini;
    ini << saved.rdbuf();
    EXPECT_NE(ini.str().find("eps2 = 0.85"), std::string::npos) << ini.str();
    EXPECT_NE(ini.str().find("motion = full"), std::string::npos) << ini.str();
    for (const Setting& setting : settingsTable()) {  // every setting the window shows
        if (setting.control_max > 0) {
            EXPECT_NE(ini.str().find(std::string(setting.key) + " = "), std::string::npos) << setting.key;
        }
    }
    EXPECT_NE(ini.str().find("description = made in the live window from wheat.png"), std::string::npos) << ini.str();

    EXPECT_NE(out.find("style: " + kStyles + "/pastel/A.png : " + kStyles + "/pastel/Ap.png"), std::string::npos)
        << out;
    EXPECT_NE(out.find(path("notes.txt") + ": "), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir_ / "analogies-styles/notes"));
    expectStyleTakesEffect(out, "style 1: \\S+ \\(" + literal(kStyles) + "/\\S+\\)");
    expectCleanExit(out);
}

// How many lines of the log hold `text`, as the test reads it while the window runs.
int countInLog(const std::string& log, const std::string& text) {
    std::ifstream in(log);
    int count = 0;
    for (std::string line; std::getline(in, line);) count += line.find(text) != std::string::npos;
    return count;
}

// Waits (a minute at most: the script's own waits end by then) for the log to hold `text` `count` times.
bool waitInLog(const std::string& log, const std::string& text, int count = 1) {
    for (int i = 0; i < 600; ++i) {
        if (countInLog(log, text) >= count) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
}

TEST_F(LiveWindowTest, KeyPaintsAKeyframeWhosePaintingsTheOutputTakesUp) {
    const std::string log = path("log.txt"), kf = path("kf");
    const std::string paint = kf + "/00001-paint.png", in_use = "keyframe 1 in use: " + paint;
    auto waitForCount = [&](const std::string& text, int count) {
        return "for i in $(seq 1 600); do [ $(grep -c \"" + text + "\" " + log + ") -ge " + std::to_string(count) +
               " ] && break; sleep 0.1; done; ";
    };
    // The script: K, then a screenshot of each painting's output; this thread paints.
    const std::string script =
        launch("", "--keyframes-dir " + kf + " --screenshot-after 3 --screenshot " + path("shot.png"), log) +
        waitFor("^screenshot", log) + kFocus + press("k") + waitFor("^keyframe 1 in use", log) +
        waitForNewestSettings(log) + press("s") + waitForCount("analogies-screenshot.png", 1) +
        waitForCount("^keyframe 1 in use", 2) + waitForNewestSettings(log) + press("s") +
        waitForCount("analogies-screenshot.png", 2) + quit(log);
    std::string out;
    std::thread window([&] { out = drive(script); });

    cv::Mat frame, first;
    const bool painted = [&] {
        if (!waitInLog(log, "keyframe 1: wrote " + kf + "/00001.png and " + paint)) return false;
        frame = cv::imread(kf + "/00001.png");
        // Painted the inverse, saved as many programs save: to another name, renamed over the copy.
        cv::imwrite(kf + "/inverse.tmp.png", cv::Scalar::all(255) - frame);
        const auto saved = std::chrono::steady_clock::now();
        fs::rename(kf + "/inverse.tmp.png", paint);
        // Said, not asserted (a loaded machine may take longer): the time the window takes to
        // use a saved painting, to the 100 ms that waitInLog looks.
        if (waitInLog(log, "keyframe 1 in use"))
            std::printf("painting saved to its keyframe in use: %.0f ms\n",
                        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - saved).count());
        if (!waitInLog(log, "analogies-screenshot.png")) return false;
        first = cv::imread(path("analogies-screenshot-output.png"));
        // Painted again, its blue alone, written in place in two steps: half, then the whole file.
        std::vector<cv::Mat> channels;
        cv::split(frame, channels);
        channels[1].setTo(0);
        channels[2].setTo(0);
        cv::Mat blue;
        cv::merge(channels, blue);
        test::writePngInPlace(paint, blue, 0.5);
        if (!waitInLog(log, "not taken until it reads whole")) return false;
        test::writePngInPlace(paint, blue);
        return waitInLog(log, "analogies-screenshot.png", 2);
    }();
    window.join();
    ASSERT_TRUE(painted) << out;

    EXPECT_EQ(frame.size(), cv::Size(80, 60));  // the working size
    // The outputs as the panel shows them, at the working size.
    const auto atWorkingSize = [&](cv::Mat shown) {
        if (!shown.empty()) cv::resize(shown, shown, frame.size(), 0, 0, cv::INTER_AREA);
        return shown;
    };
    const cv::Mat oil = atWorkingSize(cv::imread(path("shot-output.png")));
    const cv::Mat second = atWorkingSize(cv::imread(path("analogies-screenshot-output.png")));
    first = atWorkingSize(first);
    ASSERT_FALSE(oil.empty());
    ASSERT_FALSE(first.empty());
    ASSERT_FALSE(second.empty());
    const cv::Mat inverse = cv::Scalar::all(255) - frame;
    std::printf("oil's output vs the inverse keyframe: %.1f dB; the inverse painting's: %.1f dB\n",
                psnrLuma(oil, inverse), psnrLuma(first, inverse));
    EXPECT_GT(psnrLuma(first, inverse), psnrLuma(oil, inverse) + 3.0);
    const cv::Scalar blue_mean = cv::mean(second), first_mean = cv::mean(first);
    std::printf("mean BGR: the inverse painting's output %.0f %.0f %.0f, the blue one's %.0f %.0f %.0f\n",
                first_mean[0], first_mean[1], first_mean[2], blue_mean[0], blue_mean[1], blue_mean[2]);
    EXPECT_LT(blue_mean[1] + blue_mean[2], 20.0);
    EXPECT_GT(blue_mean[0], 40.0);

    // The half-written file: said once, in one line naming it, and not taken.
    EXPECT_EQ(countInLog(log, "not taken until it reads whole"), 1) << out;
    // The poll may see the file truncated, before its first half is written.
    EXPECT_TRUE(out.find("\n" + paint + ": a truncated PNG") != std::string::npos ||
                out.find("\n" + paint + ": the file is empty") != std::string::npos)
        << out;
    EXPECT_EQ(countInLog(log, in_use), 2) << out;
    expectStyleTakesEffect(out, literal(in_use));
    expectCleanExit(out);
}

}  // namespace
}  // namespace analogies

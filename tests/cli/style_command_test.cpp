// Style folders on the command line: `styles`, `style make`, and --style DIR with its settings
// under the command line's options.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "engine/settings.hpp"
#include "support/cli_runner.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

using test::Outcome;
using test::runCli;

class StyleCommand : public test::TempFolderTest {
protected:
    void SetUp() override {
        TempFolderTest::SetUp();
        cv::Mat painting(90, 120, CV_8UC3);
        cv::randu(painting, 0, 255);
        cv::GaussianBlur(painting, painting, cv::Size(), 1.0);
        cv::imwrite(path("painting.png"), painting);
        cv::Mat b(48, 64, CV_8UC3);
        cv::randu(b, 40, 200);
        cv::imwrite(path("b.png"), b);
    }
    void writeText(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
    bool same(const std::string& x, const std::string& y) const {
        const cv::Mat a = cv::imread(path(x)), b = cv::imread(path(y));
        return !a.empty() && a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0;
    }
};

TEST_F(StyleCommand, StylesListsEveryBundledStyleWithItsLine) {
    const Outcome r = runCli("styles");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    for (const char* name : {"oil", "watercolour", "pen-and-ink", "woodblock", "pointillism", "ink-wash", "pastel",
                             "texture-by-numbers"})
        EXPECT_NE(r.output.find(std::string("  ") + name + " "), std::string::npos) << name << "\n" << r.output;
    EXPECT_NE(r.output.find("(the default)"), std::string::npos) << r.output;
}

TEST_F(StyleCommand, MakesAFolderFromAPaintingThatStyleUses) {
    const Outcome made = runCli("style make --painting " + path("painting.png") + " --crop 10,5,100,80 --smooth bilateral"
                                " --radius 3 --kappa 4 --color luminance --description 'a test style' -o " + path("mine"));
    ASSERT_EQ(made.exit_code, 0) << made.output;
    for (const char* file : {"A.png", "Ap.png", "style.ini", "thumb.png", "NOTICE.md"})
        EXPECT_TRUE(fs::exists(path("mine/") + file)) << file;
    const cv::Mat a = cv::imread(path("mine/A.png")), ap = cv::imread(path("mine/Ap.png"));
    EXPECT_EQ(a.size(), cv::Size(100, 80));
    EXPECT_EQ(ap.size(), cv::Size(100, 80));
    EXPECT_GT(cv::norm(a, ap, cv::NORM_L1), 0.0) << "A must be the painting smoothed, not the painting";
    const cv::Mat painting = cv::imread(path("painting.png"));
    EXPECT_EQ(cv::norm(ap, painting(cv::Rect(10, 5, 100, 80)), cv::NORM_INF), 0.0) << "A' is the crop itself";
    std::ifstream ini(path("mine/style.ini"));
    const std::string settings((std::istreambuf_iterator<char>(ini)), std::istreambuf_iterator<char>());
    EXPECT_NE(settings.find("kappa = 4"), std::string::npos) << settings;
    EXPECT_NE(settings.find("color = luminance"), std::string::npos) << settings;
    EXPECT_NE(settings.find("description = a test style"), std::string::npos) << settings;
    EXPECT_NE(settings.find("structure = on"), std::string::npos) << "a painting's style carries structure\n" << settings;
    EXPECT_NE(settings.find("finest_candidate = coarser"), std::string::npos) << settings;

    const Outcome used = runCli("image --style " + path("mine") + " --b " + path("b.png") + " -o " + path("out.png"));
    EXPECT_EQ(used.exit_code, 0) << used.output;
    // The folder's settings are the run's: the same as giving them on the command line.
    ASSERT_EQ(runCli("image --a " + path("mine/A.png") + " --ap " + path("mine/Ap.png") + " --kappa 4 --color luminance"
                     " --structure on --b " + path("b.png") + " -o " + path("given.png")).exit_code, 0);
    EXPECT_TRUE(same("out.png", "given.png"));
    ASSERT_EQ(runCli("image --a " + path("mine/A.png") + " --ap " + path("mine/Ap.png") + " --b " + path("b.png") +
                     " -o " + path("plain.png")).exit_code, 0);
    EXPECT_FALSE(same("out.png", "plain.png")) << "the settings must change the result";
    // The command line overrides the folder.
    ASSERT_EQ(runCli("image --style " + path("mine") + " --kappa 2 --color style --structure off --b " + path("b.png") +
                     " -o " + path("overridden.png")).exit_code, 0);
    EXPECT_TRUE(same("overridden.png", "plain.png"));
}

// Every setting a run can choose is an option of style make, and lands in style.ini as given.
TEST_F(StyleCommand, MakeTakesEverySettingOfTheTable) {
    std::string options;
    std::vector<std::string> lines;
    for (const Setting& setting : settingsTable()) {
        if (setting.scope == SettingScope::StyleFile) continue;
        const double defaults = setting.get(TemporalParams());
        const double value = !setting.choices.empty() ? (defaults == 0 ? 1 : 0) : setting.max;
        options += " " + setting.option() + " " + setting.format(value);
        lines.push_back(std::string(setting.key) + " = " + setting.format(value) + "\n");
    }
    const Outcome made = runCli("style make --painting " + path("painting.png") + options + " -o " + path("all"));
    ASSERT_EQ(made.exit_code, 0) << made.output;
    std::ifstream ini(path("all/style.ini"));
    const std::string settings((std::istreambuf_iterator<char>(ini)), std::istreambuf_iterator<char>());
    for (const std::string& line : lines) EXPECT_NE(settings.find(line), std::string::npos) << line << settings;
}

TEST_F(StyleCommand, MakesALabelStyleForTextureByNumbers) {
    const Outcome made = runCli("style make --painting " + path("painting.png") + " --labels 3 -o " + path("tbn"));
    ASSERT_EQ(made.exit_code, 0) << made.output;
    const cv::Mat a = cv::imread(path("tbn/A.png"), cv::IMREAD_GRAYSCALE);
    for (auto it = a.begin<uchar>(); it != a.end<uchar>(); ++it) ASSERT_TRUE(*it == 0 || *it == 127 || *it == 255);
    std::ifstream ini(path("tbn/style.ini"));
    const std::string settings((std::istreambuf_iterator<char>(ini)), std::istreambuf_iterator<char>());
    EXPECT_NE(settings.find("labels = 3"), std::string::npos) << settings;
    EXPECT_NE(settings.find("remap = off"), std::string::npos) << settings;
}

TEST_F(StyleCommand, BadInputGetsOneLine) {
    writeText("not-an-image.png", "hello");
    cv::imwrite(path("thin.png"), cv::Mat(20, 2000, CV_8UC3, cv::Scalar(9, 99, 199)));
    cv::imwrite(path("strip.png"), cv::Mat(1, 4000, CV_8UC3, cv::Scalar(9, 99, 199)));  // nothing across at 800
    cv::imwrite(path("flat.png"), cv::Mat(100, 100, CV_8UC3, cv::Scalar(50, 50, 50)));
    struct Case {
        std::string args, message;
        int exit_code;
    };
    const Case cases[] = {
        {"--painting " + path("nosuch.jpg") + " -o " + path("s"), "nosuch.jpg: no such file", 1},
        {"--painting " + path("not-an-image.png") + " -o " + path("s"), "not an image that can be decoded", 1},
        {"--painting " + path("painting.png") + " --crop 50,50,100,100 -o " + path("s"), "lies outside", 2},
        {"--painting " + path("painting.png") + " --crop 1,2,3 -o " + path("s"), "--crop must be x,y,w,h", 2},
        {"--painting " + path("painting.png") + " --smooth sharpen -o " + path("s"), "unknown smoothing 'sharpen'", 2},
        {"--painting " + path("painting.png") + " --kappa -3 -o " + path("s"), "--kappa must be a number in [0, 100]", 2},
        {"--painting " + path("painting.png") + " --a " + path("painting.png") + " -o " + path("s"), "either --painting", 2},
        {"--painting " + path("painting.png") + " -o " + path("no/such/dir/s"), "does not exist", 2},
        {"--painting " + path("painting.png") + " --crop 2147483647,0,100,100 -o " + path("s"), "--crop must be x,y,w,h", 2},
        {"--painting " + path("painting.png") + " --crop 0,0,4294967396,100 -o " + path("s"), "--crop must be x,y,w,h", 2},
        {"--painting " + path("painting.png") + " --description \"$(printf 'two\\nlabels = 4')\" -o " + path("s"), "must be one line", 2},
        {"--painting " + path("thin.png") + " -o " + path("s"), "a style needs at least 48 px on its short side", 1},
        {"--painting " + path("strip.png") + " -o " + path("s"), "800x1 once scaled to --max-side 800", 1},
        {"--painting " + path("flat.png") + " --labels 3 -o " + path("s"), "too few tones for 3 label classes", 1},
    };
    for (const Case& c : cases) {
        const Outcome r = runCli("style make " + c.args);
        EXPECT_EQ(r.exit_code, c.exit_code) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
        EXPECT_FALSE(fs::exists(path("s"))) << c.args;
    }
}

TEST_F(StyleCommand, AnExistingFolderIsKeptUnlessForced) {
    ASSERT_EQ(runCli("style make --painting " + path("painting.png") + " -o " + path("s")).exit_code, 0);
    const auto written = fs::last_write_time(path("s/A.png"));
    const Outcome again = runCli("style make --painting " + path("painting.png") + " --radius 8 -o " + path("s"));
    EXPECT_EQ(again.exit_code, 1);
    EXPECT_NE(again.output.find("the folder exists (--force replaces"), std::string::npos) << again.output;
    EXPECT_EQ(fs::last_write_time(path("s/A.png")), written);
    const cv::Mat before = cv::imread(path("s/A.png"));
    EXPECT_EQ(runCli("style make --painting " + path("painting.png") + " --radius 8 --force -o " + path("s")).exit_code, 0);
    EXPECT_GT(cv::norm(before, cv::imread(path("s/A.png")), cv::NORM_L1), 0.0);
}

// The folder is written under a partial name and renamed whole: a run killed while it writes
// leaves nothing under the folder's name, and the next run makes it (naming what was left).
TEST_F(StyleCommand, AMakeKilledWhileItWritesLeavesNoHalfMadeFolder) {
    cv::Mat painting(2400, 3000, CV_8UC3);
    cv::randu(painting, 0, 255);
    cv::GaussianBlur(painting, painting, cv::Size(), 2.0);
    ASSERT_TRUE(cv::imwrite(path("big.jpg"), painting));
    const std::string make = test::analogiesExe() + " style make --painting " + path("big.jpg") +
                             " --max-side 3000 -o " + path("sty");
    const Outcome killed = test::runShell("cd " + path("") + "; " + make +
                                          " >/dev/null 2>&1 & pid=$!; for i in $(seq 3000); do ls -a | grep -q "
                                          "'^\\.sty\\.partial-' && break; sleep 0.01; done; kill -9 $pid; wait $pid; "
                                          "echo rc=$?");
    ASSERT_NE(killed.output.find("rc=137"), std::string::npos) << killed.output;
    EXPECT_FALSE(fs::exists(path("sty"))) << "a half-made style under the folder's name";
    const Outcome again = test::runShell(make);
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_NE(again.output.find("was left by a run that was killed"), std::string::npos) << again.output;
    for (const char* file : {"A.png", "Ap.png", "style.ini", "thumb.png", "NOTICE.md"})
        EXPECT_TRUE(fs::exists(path("sty/") + file)) << file;
}

// One malformed style among the bundled ones is named and left out; the others are listed.
TEST_F(StyleCommand, StylesLeavesOutAMalformedFolderAndNamesIt) {
    fs::create_directory(path("root"));
    ASSERT_EQ(runCli("style make --painting " + path("painting.png") + " --description fine -o " + path("root/good")).exit_code, 0);
    ASSERT_EQ(runCli("style make --painting " + path("painting.png") + " -o " + path("root/bad")).exit_code, 0);
    writeText("root/bad/style.ini", "kappa = 1\nkappa = 2\n");
    const Outcome r = runCli("styles", "ANALOGIES_STYLES=" + path("root"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("bad/style.ini:2: kappa is set twice (first on line 1) (left out)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("  good                 fine"), std::string::npos) << r.output;
    const Outcome nowhere = runCli("styles", "ANALOGIES_STYLES=" + path("nowhere"));
    EXPECT_EQ(nowhere.exit_code, 1) << nowhere.output;
    EXPECT_NE(nowhere.output.find("the styles folder does not exist"), std::string::npos) << nowhere.output;
    EXPECT_EQ(runCli("styles --frames 3").exit_code, 2);
}

TEST_F(StyleCommand, AMalformedSettingsFileIsNamedWithItsLine) {
    ASSERT_EQ(runCli("style make --painting " + path("painting.png") + " -o " + path("s")).exit_code, 0);
    writeText("s/style.ini", "kappa = 3\neps2 = high\n");
    const Outcome r = runCli("image --style " + path("s") + " --b " + path("b.png") + " -o " + path("out.png"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("style.ini:2: eps2 must be a number in [0, 1.01], got 'high'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
    fs::remove(path("s/style.ini"));
    ASSERT_EQ(test::runShell("mkfifo " + path("s/style.ini")).exit_code, 0);
    const Outcome fifo = runCli("image --style " + path("s") + " --b " + path("b.png") + " -o " + path("out.png"),
                                "timeout 20");
    EXPECT_EQ(fifo.exit_code, 1) << fifo.output;
    EXPECT_NE(fifo.output.find("style.ini: not a regular file"), std::string::npos) << fifo.output;
    const Outcome missing = runCli("image --style " + path("painting.png") + " --b " + path("b.png") + " -o " + path("o.png"));
    EXPECT_NE(missing.exit_code, 0);
    EXPECT_NE(missing.output.find("painting.png: a file, not a style folder"), std::string::npos) << missing.output;
}

// A texture-by-numbers style given ordinary footage makes it into label maps itself, as
// `analogies labels` does (classes fitted on the first frame, then kept), and says so once; a
// label clip it reads as it is.
TEST_F(StyleCommand, TextureByNumbersMakesOrdinaryFootageIntoLabelMaps) {
    const std::string clip = std::string(ANALOGIES_SOURCE_DIR) + "/recordings/demo.mp4";
    const Outcome direct = runCli("video --style texture-by-numbers -i " + clip + " --frames 3 --size 80x60 -o " +
                                  path("direct.mkv"));
    ASSERT_EQ(direct.exit_code, 0) << direct.output;
    EXPECT_NE(direct.output.find(clip + ": no label map: each shot is made into one of 4 classes"), std::string::npos)
        << direct.output;
    ASSERT_EQ(runCli("labels -i " + clip + " --classes 4 --frames 3 --size 80x60 -o " + path("labels.mkv")).exit_code, 0);
    const Outcome labels = runCli("video --style texture-by-numbers -i " + path("labels.mkv") + " -o " + path("via.mkv"));
    ASSERT_EQ(labels.exit_code, 0) << labels.output;
    EXPECT_EQ(labels.output.find("label map"), std::string::npos) << labels.output;
    const std::vector<cv::Mat> made = test::decodeVideo(path("direct.mkv")), via = test::decodeVideo(path("via.mkv"));
    ASSERT_EQ(made.size(), 3u);
    ASSERT_EQ(via.size(), 3u);
    for (size_t i = 0; i < made.size(); ++i) EXPECT_EQ(cv::norm(made[i], via[i], cv::NORM_INF), 0.0) << "frame " << i;
}

// eval style's exit code says whether every bar held: the bundled default holds them on a static
// camera; a "style" whose A' is one flat grey keeps no contrast and misses.
TEST_F(StyleCommand, EvalStyleExitsThreeWhereABarIsMissed) {
    const std::string clip = test::dataPath("video/vtest.avi");
    const Outcome held = runCli("eval style -i " + clip + " --frames 6 --size 160x120");
    EXPECT_EQ(held.exit_code, 0) << held.output;
    EXPECT_NE(held.output.find("0 bar(s) missed"), std::string::npos) << held.output;
    cv::imwrite(path("grey.png"), cv::Mat(90, 120, CV_8UC3, cv::Scalar(128, 128, 128)));
    const Outcome missed = runCli("eval style --a " + path("painting.png") + " --ap " + path("grey.png") + " -i " + clip +
                                  " --frames 4 --size 160x120 --json");
    EXPECT_EQ(missed.exit_code, 3) << missed.output;
    EXPECT_NE(missed.output.find("\"contrast\": 0,"), std::string::npos) << missed.output;
}

}  // namespace
}  // namespace analogies

// The `analogies image` command line: its error paths (message and exit code) and a real run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "support/cli_runner.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

using test::Outcome;
using test::runCli;

class ImageCommand : public test::TempFolderTest {
protected:
    void SetUp() override {
        TempFolderTest::SetUp();
        write("a.png", cv::Mat(64, 80, CV_8UC3, cv::Scalar(10, 100, 200)));
        cv::Mat ap(64, 80, CV_8UC3);
        cv::randu(ap, 0, 255);
        write("ap.png", ap);
        write("b.png", ap(cv::Rect(0, 0, 72, 56)).clone());
    }
    void write(const std::string& name, const cv::Mat& image) const { cv::imwrite(path(name), image); }
    std::string pair() const { return "--a " + path("a.png") + " --ap " + path("ap.png"); }
};

TEST_F(ImageCommand, HelpListsTheOptions) {
    const Outcome r = runCli("image --help");
    EXPECT_EQ(r.exit_code, 0);
    for (const char* option : {"--a", "--ap", "--b", "-o", "--kappa", "--levels", "--color", "--pca", "--save-source-map"})
        EXPECT_NE(r.output.find(option), std::string::npos) << option;
}

TEST_F(ImageCommand, WritesTheOutputAndTheSourceMap) {
    const Outcome r = runCli("image " + pair() + " --b " + path("b.png") + " -o " + path("out.png") +
                             " --save-source-map " + path("map.png") + " --levels 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const cv::Mat out = cv::imread(path("out.png"), cv::IMREAD_UNCHANGED);
    const cv::Mat map = cv::imread(path("map.png"), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(out.size(), cv::Size(72, 56));
    EXPECT_EQ(map.size(), cv::Size(72, 56));
    EXPECT_EQ(map.depth(), CV_16U);
}

TEST_F(ImageCommand, MissingFileIsNamed) {
    const Outcome r = runCli("image " + pair() + " --b " + path("nowhere.png") + " -o " + path("out.png"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find(path("nowhere.png") + ": no such file"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
}

TEST_F(ImageCommand, UnreadableImageIsNamed) {
    std::ofstream(path("text.png")) << "this is not a PNG";
    const Outcome r = runCli("image " + pair() + " --b " + path("text.png") + " -o " + path("out.png"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find(path("text.png") + ": not an image"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
}

TEST_F(ImageCommand, EmptyFileIsNamed) {
    std::ofstream(path("empty.png")).flush();
    const Outcome r = runCli("image --a " + path("empty.png") + " --ap " + path("ap.png") + " --b " + path("b.png") +
                             " -o " + path("out.png"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find(path("empty.png") + ": the file is empty"), std::string::npos) << r.output;
}

TEST_F(ImageCommand, ExamplePairOfDifferentSizesIsRefused) {
    write("small.png", cv::Mat(30, 40, CV_8UC3, cv::Scalar(1, 2, 3)));
    const Outcome r = runCli("image --a " + path("a.png") + " --ap " + path("small.png") + " --b " + path("b.png") +
                             " -o " + path("out.png"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("must have one size"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(path("small.png")), std::string::npos) << r.output;
}

TEST_F(ImageCommand, ImageTooSmallForTheLevelsIsRefused) {
    write("tiny.png", cv::Mat(20, 20, CV_8UC3, cv::Scalar(9, 9, 9)));
    const Outcome r = runCli("image " + pair() + " --b " + path("tiny.png") + " -o " + path("out.png") + " --levels 3");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find(path("tiny.png") + ": the target is too small for 3 pyramid levels"), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(path("out.png")));
}

TEST_F(ImageCommand, BadParametersSayTheAllowedRange) {
    const std::string base = "image " + pair() + " --b " + path("b.png") + " -o " + path("out.png");
    const Outcome kappa = runCli(base + " --kappa -1");
    EXPECT_EQ(kappa.exit_code, 2);
    EXPECT_NE(kappa.output.find("--kappa must be a number in [0, 100]"), std::string::npos) << kappa.output;
    const Outcome levels = runCli(base + " --levels 6");
    EXPECT_EQ(levels.exit_code, 2);
    EXPECT_NE(levels.output.find("--levels must be a whole number in [0, 5]"), std::string::npos) << levels.output;
    const Outcome color = runCli(base + " --color sepia");
    EXPECT_EQ(color.exit_code, 2);
    EXPECT_NE(color.output.find("--color must be one of style|luminance"), std::string::npos) << color.output;
    const Outcome unknown = runCli(base + " --frobnicate");
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.output.find("unknown option '--frobnicate'"), std::string::npos) << unknown.output;
}

TEST_F(ImageCommand, UnwritableOutputIsRefusedBeforeWork) {
    const Outcome r = runCli("image " + pair() + " --b " + path("b.png") + " -o " + path("no/such/folder/out.png"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
}

TEST_F(ImageCommand, UnknownBundledStyleListsTheKnownOnes) {
    const Outcome r = runCli("image --style nosuch --b " + path("b.png") + " -o " + path("out.png"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("unknown style 'nosuch' (bundled in "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("oil"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace analogies

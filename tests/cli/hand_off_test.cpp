// The two executables (src/cli/hand_off.hpp): `analogies` loads no video library and no OpenCV
// image module, runs stills in PNG and JPEG itself, and hands everything else to
// analogies-full with the same arguments.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "support/cli_runner.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

using test::Outcome;
using test::runCli;

class HandOff : public test::TempFolderTest {
protected:
    std::string full() const { return (fs::path(test::analogiesExe()).parent_path() / "analogies-full").string(); }
    std::string bytes(const std::string& name) const {
        std::ifstream in(path(name), std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
};

TEST_F(HandOff, TheExecutableUsersRunLoadsNoVideoLibraryNorOpenCvsImageModules) {
    const Outcome light = test::runShell("ldd " + test::analogiesExe());
    ASSERT_EQ(light.exit_code, 0) << light.output;
    for (const char* library : {"libavformat", "libavcodec", "libopencv_videoio", "libopencv_imgcodecs", "libgdal",
                                "libgstreamer", "libglfw"})
        EXPECT_EQ(light.output.find(library), std::string::npos) << library << " in\n" << light.output;
    EXPECT_NE(light.output.find("libpng16"), std::string::npos) << light.output;
    // The one it hands over to has them: the test above could fail.
    const Outcome heavy = test::runShell("ldd " + full());
    EXPECT_NE(heavy.output.find("libavformat"), std::string::npos) << heavy.output;
    EXPECT_NE(heavy.output.find("libopencv_imgcodecs"), std::string::npos) << heavy.output;
}

TEST_F(HandOff, BothExecutablesMakeTheSameStillInAnyFormat) {
    cv::Mat b(60, 80, CV_8UC3);
    cv::randu(b, 0, 255);
    cv::GaussianBlur(b, b, {7, 7}, 2.0);
    ASSERT_TRUE(cv::imwrite(path("b.bmp"), b));
    ASSERT_TRUE(cv::imwrite(path("b.png"), b));
    // A PNG made here, and a BMP read and a TIFF written there.
    for (const auto& [in, out] : {std::pair{"b.png", "light.png"}, std::pair{"b.bmp", "light.tif"}}) {
        const Outcome r = runCli("image --style oil --b " + path(in) + " -o " + path(out));
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const Outcome r = test::runShell(full() + " image --style oil --b " + path("b.png") + " -o " + path("full.png"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(bytes("light.png"), bytes("full.png"));
    const cv::Mat tif = cv::imread(path("light.tif")), png = cv::imread(path("full.png"));
    ASSERT_FALSE(tif.empty());
    EXPECT_EQ(cv::norm(tif, png, cv::NORM_INF), 0);
}

TEST_F(HandOff, AMissingOrWrongFullExecutableIsSaidInOneLine) {
    fs::copy_file(test::analogiesExe(), path("analogies"));
    fs::permissions(path("analogies"), fs::perms::owner_all);
    const Outcome help = test::runShell(path("analogies") + " --help");
    EXPECT_EQ(help.exit_code, 0) << help.output;
    const Outcome video = test::runShell(path("analogies") + " video --help");
    EXPECT_EQ(video.exit_code, 1);
    EXPECT_NE(video.output.find("analogies: " + path("analogies-full") + ": cannot be run (No such file or directory)"),
              std::string::npos)
        << video.output;
    EXPECT_EQ(std::count(video.output.begin(), video.output.end(), '\n'), 1) << video.output;
    // Itself under the other's name would exec itself for ever.
    fs::create_symlink("analogies", path("analogies-full"));
    const Outcome loop = test::runShell("timeout 20 " + path("analogies") + " video --help");
    EXPECT_EQ(loop.exit_code, 1) << loop.output;
    EXPECT_NE(loop.output.find("analogies: " + path("analogies-full") + ": is this executable itself"),
              std::string::npos)
        << loop.output;
}

}  // namespace
}  // namespace analogies

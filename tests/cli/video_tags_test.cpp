// What an output says of its pixels beside their values: the input's pixel
// shape (a 720x576 16:15 clip must not play at 5:4) and the colour conversion
// its YUV holds, so that players do not guess (BT.709 for HD, which shifts
// colours that were made with BT.601).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "io/video_io.hpp"
#include "support/cli_runner.hpp"

namespace analogies {
namespace {

class VideoTagsTest : public test::TempFolderTest {
protected:
    // ffprobe's value of `entry` for the first video stream
    // ("sample_aspect_ratio", "color_space").
    std::string probe(const std::string& file, const std::string& entry) {
        const test::Outcome r = test::runShell("ffprobe -v error -select_streams v:0 -show_entries stream=" + entry +
                                               " -of default=nw=1:nk=1 " + file);
        std::string value = r.output;
        while (!value.empty() && (value.back() == '\n' || value.back() == ' ')) value.pop_back();
        return value;
    }
    void make(const std::string& file, const std::string& filters, const std::string& codec) {
        ASSERT_EQ(test::runShell("ffmpeg -loglevel error -f lavfi -i "
                                 "testsrc=size=96x64:rate=10 -frames:v 4 -vf " +
                                 filters + " " + codec + " " + file)
                      .exit_code,
                  0);
    }
    test::Outcome stylize(const std::string& in, const std::string& out, const std::string& extra = "") {
        return test::runCli("video --style oil --style-cache off --independent --levels 1 -i " + in + " -o " + out +
                            " " + extra);
    }
};

TEST_F(VideoTagsTest, ThePixelShapeIsKeptInEveryContainerAndInY4m) {
    make(path("in.mkv"), "setsar=16/15", "-c:v ffv1");
    ASSERT_EQ(probe(path("in.mkv"), "sample_aspect_ratio"), "16:15");
    for (const std::string out : {"out.mp4", "out.mkv", "out.avi", "out.y4m"}) {
        const test::Outcome r = stylize(path("in.mkv"), path(out));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_EQ(probe(path(out), "sample_aspect_ratio"), "16:15") << out;
    }
    // Through y4m and back: the A field is read as well as written.
    ASSERT_EQ(stylize(path("out.y4m"), path("again.mkv")).exit_code, 0);
    EXPECT_EQ(probe(path("again.mkv"), "sample_aspect_ratio"), "16:15");
}

TEST_F(VideoTagsTest, APictureScaledOutOfShapeKeepsItsShapeOnScreen) {
    make(path("in.mkv"), "setsar=16/15", "-c:v ffv1");
    // 96x64 at 16:15 shows as 102.4x64; at 64x64 a pixel must be 1.6 times as
    // wide as it is high.
    const test::Outcome r = stylize(path("in.mkv"), path("out.mkv"), "--size 64x64");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(probe(path("out.mkv"), "sample_aspect_ratio"), "8:5");
    // Square pixels stay untagged, scaled or not.
    make(path("square.mkv"), "null", "-c:v ffv1");
    ASSERT_EQ(stylize(path("square.mkv"), path("square-out.mkv"), "--size 64x64").exit_code, 0);
    const std::string sar = probe(path("square-out.mkv"), "sample_aspect_ratio");
    EXPECT_TRUE(sar == "N/A" || sar == "1:1" || sar == "0:1") << sar;
}

TEST_F(VideoTagsTest, H264SaysWhichMatrixAndRangeItHolds) {
    // Untagged input: the values are BT.601, studio range, and the file says so.
    make(path("plain.mkv"), "null", "-c:v ffv1");
    ASSERT_EQ(stylize(path("plain.mkv"), path("plain.mp4")).exit_code, 0);
    EXPECT_EQ(probe(path("plain.mp4"), "color_space"), "smpte170m");
    EXPECT_EQ(probe(path("plain.mp4"), "color_range"), "tv");
    // Lossless RGB says it is RGB.
    ASSERT_EQ(stylize(path("plain.mkv"), path("plain-out.mkv")).exit_code, 0);
    EXPECT_EQ(probe(path("plain-out.mkv"), "color_space"), "gbr");
    EXPECT_EQ(probe(path("plain-out.mkv"), "color_range"), "pc");
}

TEST_F(VideoTagsTest, TheInputsColourTagsAreKept) {
    // BT.709 YUV, full range by its tag alone: decoded without the tags, its
    // values go back the same way, so that with the same tags the output plays as
    // the input does.
    make(path("hd.mkv"), "format=yuv420p",
         "-c:v ffv1 -colorspace bt709 -color_primaries bt709 -color_trc bt709 "
         "-color_range pc");
    ASSERT_EQ(probe(path("hd.mkv"), "color_space"), "bt709");
    ASSERT_EQ(stylize(path("hd.mkv"), path("out.mp4")).exit_code, 0);
    EXPECT_EQ(probe(path("out.mp4"), "color_space"), "bt709");
    EXPECT_EQ(probe(path("out.mp4"), "color_primaries"), "bt709");
    EXPECT_EQ(probe(path("out.mp4"), "color_transfer"), "bt709");
    EXPECT_EQ(probe(path("out.mp4"), "color_range"), "pc");
    // Full range by the pixel format (H.264's decoder gives yuvj420p): the
    // decoder applied it, and the output holds studio range.
    make(path("full.mp4"), "format=yuv420p", "-c:v libx264 -color_range pc");
    ASSERT_EQ(probe(path("full.mp4"), "pix_fmt"), "yuvj420p");
    ASSERT_EQ(stylize(path("full.mp4"), path("full-out.mp4")).exit_code, 0);
    EXPECT_EQ(probe(path("full-out.mp4"), "color_range"), "tv");
}

// A rate that no number of thousandths gives, and the chroma siting, as the input's header says.
TEST_F(VideoTagsTest, AY4mOutputKeepsTheRateAndChromaSitingOfAY4mInput) {
    ASSERT_EQ(test::runShell(
                  "ffmpeg -loglevel error -f lavfi -i testsrc=size=64x48:rate=30 -frames:v 3 -pix_fmt yuv420p -f "
                  "yuv4mpegpipe - | LC_ALL=C sed '1s/ F[0-9:]* / F1000000:33367 /; 1s/ C420[a-z0-9]*/ C420mpeg2/' > " +
                  path("in.y4m"))
                  .exit_code,
              0);
    const test::Outcome r = stylize(path("in.y4m"), path("out.y4m"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(path("in.y4m")), out(path("out.y4m"));
    std::string in_header, out_header;
    std::getline(in, in_header);
    std::getline(out, out_header);
    ASSERT_NE(in_header.find(" F1000000:33367 "), std::string::npos) << in_header;
    EXPECT_NE(out_header.find(" F1000000:33367 "), std::string::npos) << out_header;
    EXPECT_NE(out_header.find(" C420mpeg2"), std::string::npos) << out_header;
}

// A file may hold a small preview stream beside the main one, in either order: the frames come
// from the largest picture, and the other stream is said as left out.
TEST_F(VideoTagsTest, TheLargestVideoStreamIsTheOneStylized) {
    ASSERT_EQ(test::runShell("ffmpeg -loglevel error -f lavfi -i testsrc=size=64x48:rate=10 -f lavfi -i "
                             "testsrc2=size=96x54:rate=10 -map 0 -map 1 -frames:v 4 -c:v ffv1 " +
                             path("two.mkv"))
                  .exit_code,
              0);
    const test::Outcome r = stylize(path("two.mkv"), path("out.mkv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(probe(path("out.mkv"), "width") + "x" + probe(path("out.mkv"), "height"), "96x54");
    EXPECT_NE(r.output.find(path("two.mkv") +
                            ": video stream 0 (ffv1, 64x48) is left out: the frames come from the file's largest "
                            "video stream"),
              std::string::npos)
        << r.output;
}

// A phone's portrait clip is stored landscape, with a display matrix that turns it: its frames
// are read upright, as ffmpeg and every player show them.
TEST_F(VideoTagsTest, AClipWithADisplayMatrixIsReadUpright) {
    make(path("flat.mp4"), "null", "-c:v libx264");
    ASSERT_EQ(test::runShell("ffmpeg -loglevel error -i " + path("flat.mp4") + " -c copy -metadata:s:v:0 rotate=90 " +
                             path("turned.mp4") + " && ffmpeg -loglevel error -i " + path("turned.mp4") +
                             " -frames:v 1 " + path("upright.png"))
                  .exit_code,
              0);
    const cv::Mat upright = cv::imread(path("upright.png"));
    ASSERT_EQ(upright.size(), cv::Size(64, 96)) << "ffmpeg did not turn the clip";
    VideoReader reader(path("turned.mp4"));
    cv::Mat frame;
    ASSERT_TRUE(reader.read(frame));
    ASSERT_EQ(frame.size(), upright.size());
    // Turned the wrong way, the test pattern differs by about 100 grey levels a pixel.
    EXPECT_LT(cv::norm(frame, upright, cv::NORM_L1) / frame.total(), 3.0);
}

}  // namespace
}  // namespace analogies

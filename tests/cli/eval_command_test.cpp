// `analogies eval` on awkward inputs: JSON that always parses, lengths that differ said, a .flo
// header checked against its file before anything is allocated.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "support/cli_runner.hpp"

namespace analogies {
namespace {

using test::Outcome;
using test::runCli;

const std::string kLabelsClip = std::string(ANALOGIES_SOURCE_DIR) + "/tests/data/labels_vtest.mkv";

class EvalCommand : public test::TempFolderTest {};

bool validJson(const std::string& text) {
    return test::runShell("printf '%s' '" + text + "' | python3 -c 'import json, sys; json.loads(sys.stdin.read())'")
               .exit_code == 0;
}

TEST_F(EvalCommand, IdenticalInputsGiveNullWithItsReasonNotInf) {
    cv::Mat image(40, 60, CV_8UC3);
    cv::randu(image, 0, 255);
    cv::imwrite(path("x.png"), image);
    const Outcome r = runCli("eval psnr --a " + path("x.png") + " --b " + path("x.png") + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string json = r.output.substr(0, r.output.find('\n'));
    EXPECT_NE(json.find("\"psnr_db\": null, \"psnr_db_note\": \"infinite: a division by zero (for PSNR: the two are identical)\""), std::string::npos)
        << json;
    EXPECT_EQ(json.find("inf"), json.find("infinite")) << json;
    EXPECT_TRUE(validJson(json)) << json;
}

TEST_F(EvalCommand, ClipsOfDifferentLengthsAreComparedOverTheShorterAndSaySo) {
    ASSERT_EQ(runCli("labels -i " + kLabelsClip + " --frames 10 -o " + path("short.mkv")).exit_code, 0);
    const Outcome r = runCli("eval psnr --a " + kLabelsClip + " --b " + path("short.mkv") + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("is longer than " + path("short.mkv") + ": compared over the first 10 frames"),
              std::string::npos) << r.output;
    EXPECT_NE(r.output.find("\"frames\": 10"), std::string::npos) << r.output;
}

TEST_F(EvalCommand, AFloHeaderThatLiesIsRefusedBeforeAllocating) {
    {
        std::ofstream flo(path("lie.flo"), std::ios::binary);
        const float tag = 202021.25f;
        const int32_t width = 90000, height = 90000;  // 65 GB of vectors, in a 20-byte file
        flo.write(reinterpret_cast<const char*>(&tag), 4).write(reinterpret_cast<const char*>(&width), 4);
        flo.write(reinterpret_cast<const char*>(&height), 4).write("12345678", 8);
    }
    cv::imwrite(path("f.png"), cv::Mat(8, 8, CV_8UC3, cv::Scalar(1, 2, 3)));
    const Outcome r = runCli("eval epe --frame0 " + path("f.png") + " --frame1 " + path("f.png") + " --flow " +
                             path("lie.flo"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("lie.flo: its header says 90000x90000 (64800000012 bytes) but the file has 20 bytes"),
              std::string::npos) << r.output;
}

// A constant grey clip has no scene, detail or flicker to compare: those figures are undefined
// (null with a note in JSON, "undefined (why)" in the table), never a 0 that holds, and the run
// does not pass (exit 3).
TEST_F(EvalCommand, AFlatClipGivesUndefinedFiguresThatNeverHold) {
    ASSERT_EQ(test::runShell("ffmpeg -v error -f lavfi -i color=gray:size=64x48:rate=10 -frames:v 3 -c:v ffv1 " +
                             path("grey.mkv")).exit_code, 0);
    const std::string args = "eval style --faces off -i " + path("grey.mkv") + " --size 64x48 --frames 3";
    const Outcome json = runCli(args + " --json");
    EXPECT_EQ(json.exit_code, 3) << json.output;
    EXPECT_TRUE(validJson(json.output.substr(0, json.output.find('\n')))) << json.output;
    for (const char* figure : {"content", "contrast", "flicker_ratio", "structure"})
        EXPECT_NE(json.output.find("\"" + std::string(figure) + "\": null, \"" + figure + "_note\": \"undefined: "),
                  std::string::npos) << figure << "\n" << json.output;
    EXPECT_NE(json.output.find("\"bars_unmeasured\": "), std::string::npos) << json.output;
    const Outcome table = runCli(args);
    EXPECT_EQ(table.exit_code, 3) << table.output;
    EXPECT_NE(table.output.find("content          undefined (B is flat: it has no scene to keep)"), std::string::npos)
        << table.output;
    for (const char* figure : {"content ", "contrast ", "flicker_ratio ", "structure "}) {
        const size_t line = table.output.find(std::string("  ") + figure);
        ASSERT_NE(line, std::string::npos) << figure << "\n" << table.output;
        const std::string text = table.output.substr(line, table.output.find('\n', line) - line);
        EXPECT_EQ(text.find("holds"), std::string::npos) << text;
        EXPECT_NE(text.find("undefined ("), std::string::npos) << text;
    }
}

TEST_F(EvalCommand, SizesTooSmallToMeasureAreRefusedBeforeAnyWork) {
    const Outcome style = runCli("eval style --faces off -i " + kLabelsClip + " --size 8x8");
    EXPECT_EQ(style.exit_code, 2) << style.output;
    EXPECT_NE(style.output.find("--size 8x8: 8x8 is smaller than the 12x12 needed by the synthesis and the reference "
                                "flow (OpenCV's DIS)"), std::string::npos) << style.output;
    const Outcome warp = runCli("eval warp -i " + kLabelsClip + " --result " + kLabelsClip + " --size 10x10");
    EXPECT_EQ(warp.exit_code, 2) << warp.output;
    EXPECT_NE(warp.output.find("--size 10x10: 10x10 is smaller than the 12x12"), std::string::npos) << warp.output;
    EXPECT_EQ(warp.output.find("OpenCV"), warp.output.find("OpenCV's DIS")) << warp.output;
}

}  // namespace
}  // namespace analogies

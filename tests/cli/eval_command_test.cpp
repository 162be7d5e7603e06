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

const std::string kClip = std::string(ANALOGIES_SOURCE_DIR) + "/tests/data/labels_vtest.mkv";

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
    ASSERT_EQ(runCli("labels -i " + kClip + " --frames 10 -o " + path("short.mkv")).exit_code, 0);
    const Outcome r = runCli("eval psnr --a " + kClip + " --b " + path("short.mkv") + " --json");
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

}  // namespace
}  // namespace analogies

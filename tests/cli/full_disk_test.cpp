// Outputs that run out of room mid-run: a RAM disk that another process fills
// while frames are still coming, and a file size limit (ulimit -f). Every
// writer keeps a playable output with every frame it reports, and the run ends
// non-zero with one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <regex>

#include "io/video_io.hpp"
#include "support/cli_runner.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

// More than x264 holds back (its lookahead): the disk must fill under the
// encoder.
constexpr int kFedFrames = 64, kFramesBeforeTheFill = 3;
const cv::Size kSize(160, 120);

class FullDisk : public test::TempFolderTest {
protected:
    // The demo clip, twice over, as a y4m stream, fed to the command's stdin in
    // two parts: the disk is filled by another process (dd) between them, so it
    // fills while the run goes on whatever the machine's speed. Before the fill
    // the script waits (60 s at most) until the files under disk/ hold
    // `written_bytes`, a frame written where the output writes each frame as it
    // comes (y4m, a sequence; a container's muxer holds its first frames back).
    std::string fillingScript(const std::string& command, long written_bytes = 0) {
        const std::string stream = path("in.y4m");
        {
            VideoWriter writer(stream, kSize, VideoReader(test::demoClip()).fps());
            for (int pass = 0; pass < 2; ++pass) {
                VideoReader reader(test::demoClip());
                cv::Mat frame, small;
                while (writer.framesWritten() < kFedFrames && reader.read(frame)) {
                    cv::resize(frame, small, kSize, 0, 0, cv::INTER_AREA);
                    writer.write(small);
                }
            }
            EXPECT_EQ(writer.framesWritten(), kFedFrames);
            writer.close();
        }
        std::ifstream in(stream);
        std::string header;
        std::getline(in, header);
        const size_t first_part = header.size() + 1 + kFramesBeforeTheFill * (6 + kSize.area() * 3 / 2);
        const std::string script = path("fill.sh");
        std::ofstream(script) << "mkdir -p " << path("disk/out") << "\n{ head -c " << first_part << " " << stream
                              << "; sleep 1; " << waitForBytes(path("disk"), written_bytes)
                              << "dd if=/dev/zero of=" << path("disk/fill") << " bs=64k 2>/dev/null; tail -c +"
                              << first_part + 1 << " " << stream << "; } | " << command << "\ncode=$?; ls -A "
                              << path("disk") << "; cp -r " << path("disk") << "/out* " << path(".")
                              << " 2>/dev/null; exit $code\n";
        return "sh " + script;
    }

    // Shell that waits until the files under `disk` hold `bytes` in all, 60 s at most.
    static std::string waitForBytes(const std::string& disk, long bytes) {
        const std::string held = "$(find " + disk + " -type f -printf '%s\\n' | awk '{s += $1} END {print s + 0}')";
        return "i=0; until [ " + held + " -ge " + std::to_string(bytes) +
               " ] || [ $i -ge 600 ]; do sleep 0.1; i=$((i + 1)); done; ";
    }

    // The run stopped on the full disk with one line, and the output holds the
    // frames it says.
    void expectStoppedAndKept(const test::Outcome& r, const std::string& output, const std::string& kept) {
        EXPECT_EQ(r.exit_code, 1) << r.output;
        std::smatch m;
        const std::regex stopped(std::regex_replace(output, std::regex(R"([.^$|()\[\]{}*+?\\%])"), R"(\$&)") +
                                 ": the disk is full.*; stopped after (\\d+) frames?, which the output "
                                 "keeps");
        ASSERT_TRUE(std::regex_search(r.output, m, stopped)) << r.output;
        const int frames = std::stoi(m[1]);
        EXPECT_GE(frames, 1);
        EXPECT_LT(frames, kFedFrames);
        EXPECT_EQ(test::countFrames(kept), frames);
        EXPECT_EQ(r.output.find(".partial"), std::string::npos) << "no partial file left: " << r.output;
        EXPECT_EQ(r.output.find("libpng"), std::string::npos) << "the one line is ours: " << r.output;
    }
};

class FullDiskVideo : public FullDisk, public ::testing::WithParamInterface<std::string> {};

TEST_P(FullDiskVideo, ADiskFilledByAnotherProcessKeepsEveryFrameFinished) {
    const std::string output = GetParam();
    const std::optional<test::Outcome> r = test::runOnRamDisk(
        path("disk"), "size=4m",
        fillingScript(std::string(ANALOGIES_EXE) + " video --style oil -i - -o " + path("disk/" + output),
                      output == "out.y4m"        ? kSize.area() * 3 / 2
                      : output == "out/%04d.png" ? 1
                                                 : 0));
    if (!r) GTEST_SKIP() << "no mount namespace here (needs root): skipped";
    expectStoppedAndKept(*r, path("disk/" + output), path(output));
}

INSTANTIATE_TEST_SUITE_P(EveryWriter, FullDiskVideo,
                         ::testing::Values("out.mkv", "out.mp4", "out.avi", "out.y4m", "out/%04d.png"),
                         [](const auto& info) {
                             return info.param.substr(4, 3) == "%04" ? "sequence" : info.param.substr(4);
                         });

TEST_F(FullDisk, LabelsOnADiskFilledByAnotherProcessKeepsItsFrames) {
    const std::optional<test::Outcome> r = test::runOnRamDisk(
        path("disk"), "size=4m", fillingScript(std::string(ANALOGIES_EXE) + " labels -i - -o " + path("disk/out.mkv")));
    if (!r) GTEST_SKIP() << "no mount namespace here (needs root): skipped";
    expectStoppedAndKept(*r, path("disk/out.mkv"), path("out.mkv"));
}

// A disk that takes not one whole frame leaves no file: a y4m header alone, or an empty
// sequence, is nothing to play.
TEST_F(FullDisk, ADiskThatTakesNoWholeFrameLeavesNoFile) {
    for (const std::string output : {"out.y4m", "out/%04d.png"}) {
        const std::optional<test::Outcome> r = test::runOnRamDisk(
            path("disk"), "size=1m",
            "mkdir -p " + path("disk/out") + "; dd if=/dev/zero of=" + path("disk/fill") + " bs=64k 2>/dev/null; " +
                ANALOGIES_EXE + " video --style oil -i " + test::demoClip() + " --size 160x120 --frames 4 -o " +
                path("disk/" + output) + "; code=$?; ls -A " + path("disk") + " " + path("disk/out") + "; exit $code");
        if (!r) GTEST_SKIP() << "no mount namespace here (needs root): skipped";
        EXPECT_EQ(r->exit_code, 1) << r->output;
        EXPECT_NE(r->output.find(": the disk is full"), std::string::npos) << r->output;
        EXPECT_NE(r->output.find("; nothing was written"), std::string::npos) << r->output;
        EXPECT_EQ(r->output.find("out.y4m\n"), std::string::npos) << r->output;
        EXPECT_EQ(r->output.find("0001.png"), std::string::npos) << r->output;
        EXPECT_EQ(r->output.find(".partial"), std::string::npos) << r->output;
    }
}

// A test per container, so that each fits ctest's time limit under AddressSanitizer.
class FullDiskRecording : public FullDisk, public ::testing::WithParamInterface<std::string> {};

TEST_P(FullDiskRecording, ALiveRecordingOnADiskFilledByAnotherProcessKeepsItsFrames) {
    const std::string output = GetParam();
    const std::optional<test::Outcome> r = test::runOnRamDisk(
        path("disk"), "size=4m",
        fillingScript(std::string(ANALOGIES_EXE) + " live --headless --lock-step --style oil -i - --record " +
                      path("disk/" + output)));
    if (!r) GTEST_SKIP() << "no mount namespace here (needs root): skipped";
    EXPECT_NE(r->output.find(path("disk/" + output) + ": the disk is full"), std::string::npos) << r->output;
    EXPECT_NE(r->exit_code, 0) << r->output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r->output, m, std::regex("keeps its (\\d+) frames"))) << r->output;
    EXPECT_GE(std::stoi(m[1]), 1);
    EXPECT_EQ(test::countFrames(path(output)), std::stoi(m[1])) << r->output;
}

INSTANTIATE_TEST_SUITE_P(EveryRecording, FullDiskRecording, ::testing::Values("out.mkv", "out.mp4"),
                         [](const auto& info) { return info.param.substr(4); });

struct Limit {
    std::string output;
    int blocks;  // of 512 bytes, as dash's ulimit -f counts: below what the whole clip takes in that format
};
void PrintTo(const Limit& limit, std::ostream* os) { *os << limit.output << " at " << limit.blocks / 2 << " KiB"; }
class FileSizeLimit : public FullDisk, public ::testing::WithParamInterface<Limit> {};

// Without SIGXFSZ ignored the process is killed at the limit and leaves only a
// hidden partial.
TEST_P(FileSizeLimit, IsTreatedAsAFullDisk) {
    const std::string output = path(GetParam().output);
    const test::Outcome r =
        test::runShell("ulimit -f " + std::to_string(GetParam().blocks) + "; exec " + std::string(ANALOGIES_EXE) +
                       " video --style oil -i " + test::demoClip() + " --size 160x120 -o " + output);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m,
                                  std::regex(": the file size limit is reached \\(ulimit -f.*; stopped "
                                             "after (\\d+) frames?, which the output keeps")))
        << r.output;
    EXPECT_GE(std::stoi(m[1]), 1);
    EXPECT_EQ(test::countFrames(output), std::stoi(m[1]));
    EXPECT_TRUE(partialFiles().empty());
}

INSTANTIATE_TEST_SUITE_P(EveryContainer, FileSizeLimit,
                         ::testing::Values(Limit{"out.mkv", 400}, Limit{"out.mp4", 40}, Limit{"out.y4m", 400}),
                         [](const auto& info) { return info.param.output.substr(4); });

}  // namespace
}  // namespace analogies

// What every command does alike: its stdout checked at exit, --version, --opt=value, one number
// syntax, and `-` as standard input or output or refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "support/cli_runner.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

using test::Outcome;
using test::runCli;

const std::string kSource = ANALOGIES_SOURCE_DIR;
const std::string kPhoto = kSource + "/recordings/demo.png";

// Commands that print to stdout and end at once.
const std::vector<std::string> kPrinters = {"--help", "--version", "styles", "video --help",
                                            "eval psnr --a " + kPhoto + " --b " + kPhoto + " --json"};

bool oneLine(const std::string& text) { return !text.empty() && text.find('\n') == text.size() - 1; }

// `args` with stdout a pipe whose reader has closed it before the run starts (no race).
Outcome runIntoClosedPipe(const std::string& args) {
    int fds[2];
    EXPECT_EQ(pipe(fds), 0);
    close(fds[0]);
    const Outcome r = test::runShell("{ " + test::analogiesExe() + " " + args + " 2>&1 >&" + std::to_string(fds[1]) + "; }");
    close(fds[1]);
    return r;
}

TEST(Conventions, AStdoutThatCannotBeWrittenIsAnErrorInOneLine) {
    for (const std::string& command : kPrinters) {
        const Outcome r = test::runShell("{ " + test::analogiesExe() + " " + command + " > /dev/full; }");
        EXPECT_EQ(r.exit_code, 1) << command << "\n" << r.output;
        EXPECT_TRUE(oneLine(r.output)) << command << "\n" << r.output;
        EXPECT_NE(r.output.find("stdout: could not be written: No space left on device"), std::string::npos)
            << command << "\n" << r.output;
    }
}

TEST(Conventions, AReaderThatWentAwayEndsEveryCommandWith141) {
    for (const std::string& command : kPrinters) {
        const Outcome r = runIntoClosedPipe(command);
        EXPECT_EQ(r.exit_code, 141) << command << "\n" << r.output;
        EXPECT_TRUE(oneLine(r.output)) << command << "\n" << r.output;
        EXPECT_NE(r.output.find("stdout: the reader closed the pipe"), std::string::npos) << command << "\n" << r.output;
    }
}

TEST(Conventions, VersionPrintsTheProjectsVersion) {
    const Outcome r = runCli("--version 2>/dev/null");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.output, std::string("analogies ") + ANALOGIES_VERSION + "\n");
}

TEST(Conventions, HelpOfACommandIsItsOwnAndStrayWordsAreRefused) {
    const Outcome video = runCli("help video 2>&1"), own = runCli("video --help 2>&1");
    EXPECT_EQ(video.exit_code, 0) << video.output;
    EXPECT_EQ(video.output, own.output);  // handed to analogies-full by the same path
    const Outcome image = runCli("help image 2>&1");
    EXPECT_EQ(image.exit_code, 0);
    EXPECT_EQ(image.output, runCli("image --help 2>&1").output);
    const Outcome unknown = runCli("help paint 2>&1");
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_EQ(unknown.output,
              "analogies help: give one command to show the help of (see analogies --help), got 'paint'\n");
    const Outcome version = runCli("--version extra 2>&1");
    EXPECT_EQ(version.exit_code, 2);
    EXPECT_EQ(version.output, "analogies --version: takes nothing after it, got 'extra'\n");
}

class ConventionsInAFolder : public test::TempFolderTest {};

// A file named with a newline and an escape sequence is said with them as \xNN: the success line
// stays one line and cannot drive the terminal (errors were escaped already).
TEST_F(ConventionsInAFolder, ControlBytesOfAFileNameAreSaidEscaped) {
    const std::string name = path("a\nb\x1b[31m.png");
    const Outcome r = runCli("image --style oil --b " + kPhoto + " -o '" + name + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(name));
    EXPECT_TRUE(oneLine(r.output)) << r.output;
    EXPECT_NE(r.output.find("a\\x0ab\\x1b[31m.png: "), std::string::npos) << r.output;
}

TEST(Conventions, OptionsTakeTheirValueAfterAnEqualsSign) {
    const Outcome r = runCli("eval psnr --a=" + kPhoto + " --b=" + kPhoto + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("\"psnr_db\""), std::string::npos) << r.output;
    const Outcome flag = runCli("eval psnr --a=" + kPhoto + " --b=" + kPhoto + " --json=yes");
    EXPECT_EQ(flag.exit_code, 2);
    EXPECT_NE(flag.output.find("option --json takes no value, got '--json=yes'"), std::string::npos) << flag.output;
}

TEST(Conventions, NumbersAreDecimalWithNothingAroundThem) {
    // Each is read before the missing target is: a number taken would end in its error (exit 1).
    const std::string run = "bench image --b /nonexistent/b.png ";
    for (const std::string bad : {"--kappa 0x1", "--kappa ' 2'", "--kappa '2 '", "--kappa inf", "--runs ' 3'",
                                   "--runs 0x3", "--size ' 64x48'", "--size '64x 48'", "--size 64x+48", "--ann-eps=1e"}) {
        const Outcome r = runCli(run + bad);
        EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
        const std::string option = bad.substr(0, bad.find_first_of(" ="));
        EXPECT_NE(r.output.find(option + " must be"), std::string::npos) << bad << "\n" << r.output;
        EXPECT_TRUE(oneLine(r.output)) << bad << "\n" << r.output;
    }
    const Outcome good = runCli(run + "--kappa 1e+00 --ann-eps -0 --runs 3 --size 64x48");
    EXPECT_EQ(good.exit_code, 1) << good.output;
    EXPECT_NE(good.output.find("/nonexistent/b.png"), std::string::npos) << good.output;
}

class Dash : public test::TempFolderTest {
protected:
    std::string inFolder() const { return "cd " + dir_.string() + " && "; }
    // What `args` writes to stdout alone, and to stderr alone.
    Outcome stdoutOf(const std::string& args) const {
        return test::runShell(inFolder() + "{ " + test::analogiesExe() + " " + args + " 2>/dev/null; }");
    }
    Outcome stderrOf(const std::string& args) const {
        return test::runShell(inFolder() + "{ " + test::analogiesExe() + " " + args + " >/dev/null; }");
    }
    const std::string clip_ = kSource + "/tests/data/labels_vtest.mkv";
};

TEST_F(Dash, StatsAndProgressGoToStdout) {
    const Outcome stats = stdoutOf("video --style oil -i " + clip_ + " -o out.mkv --size 64x48 --frames 2 --stats -");
    EXPECT_EQ(stats.exit_code, 0) << stats.output;
    EXPECT_EQ(stats.output.rfind("frame,first,cut,total_ms,", 0), 0u) << stats.output;
    EXPECT_EQ(std::count(stats.output.begin(), stats.output.end(), '\n'), 3) << stats.output;  // the header, 2 frames
    const Outcome progress = stdoutOf("labels -i " + clip_ + " -o labels.mkv --frames 2 --progress=-");
    EXPECT_EQ(progress.exit_code, 0) << progress.output;
    EXPECT_NE(progress.output.find("progress=end\n"), std::string::npos) << progress.output;
    EXPECT_FALSE(fs::exists(path("-")));
}

TEST_F(Dash, TwoStreamsOnStdoutAreRefused) {
    const Outcome frames = stderrOf("video --style oil -i " + clip_ + " -o - --stats -");
    EXPECT_EQ(frames.exit_code, 2);
    EXPECT_NE(frames.output.find("--stats - is the same file as -o -"), std::string::npos) << frames.output;
    const Outcome both = runCli("video --style oil -i " + clip_ + " -o out.mkv --stats - --progress -", inFolder());
    EXPECT_EQ(both.exit_code, 2);
    EXPECT_NE(both.output.find("--stats - and --progress - are both stdout"), std::string::npos) << both.output;
    const Outcome progress = stderrOf("video --style oil -i " + clip_ + " -o - --progress -");
    EXPECT_EQ(progress.exit_code, 2);
    EXPECT_NE(progress.output.find("--progress -: stdout carries the frames"), std::string::npos) << progress.output;
}

TEST_F(Dash, AFileOptionWithoutAStreamRefusesIt) {
    for (const std::string& command : std::vector<std::string>{"image --b - -o out.png", "image --b b.png -o -", "image --b b.png -o out.png --style-cache -",
                                       "video -i " + clip_ + " -o out.mkv --contact-sheet=-",
                                       "bench video -i " + clip_ + " --save-baseline -"}) {
        const Outcome r = runCli(command, inFolder());
        EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
        EXPECT_NE(r.output.find(" -: this option takes no standard input or output, only a file (a file named - is ./-)"),
                  std::string::npos) << command << "\n" << r.output;
        EXPECT_TRUE(oneLine(r.output)) << command << "\n" << r.output;
    }
    EXPECT_FALSE(fs::exists(path("-")));
}

}  // namespace
}  // namespace analogies

// What every command does alike: its stdout checked at exit, --version, --opt=value, one number
// syntax, and `-` as standard input or output or refused.
#include <gtest/gtest.h>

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
const std::string kExe = ANALOGIES_EXE;

// Commands that print to stdout and end at once.
const std::vector<std::string> kPrinters = {"--help", "--version", "styles", "video --help",
                                            "eval psnr --a " + kPhoto + " --b " + kPhoto + " --json"};

bool oneLine(const std::string& text) { return !text.empty() && text.find('\n') == text.size() - 1; }

// `args` with stdout a pipe whose reader has closed it before the run starts (no race).
Outcome runIntoClosedPipe(const std::string& args) {
    int fds[2];
    EXPECT_EQ(pipe(fds), 0);
    close(fds[0]);
    const Outcome r = test::runShell("{ " + kExe + " " + args + " 2>&1 >&" + std::to_string(fds[1]) + "; }");
    close(fds[1]);
    return r;
}

TEST(Conventions, AStdoutThatCannotBeWrittenIsAnErrorInOneLine) {
    for (const std::string& command : kPrinters) {
        const Outcome r = test::runShell("{ " + kExe + " " + command + " > /dev/full; }");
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

}  // namespace
}  // namespace analogies

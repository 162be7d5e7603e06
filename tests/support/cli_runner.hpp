// Runs the real `analogies` executable for the command-line tests, in a fresh folder per test.
#pragma once
#include <filesystem>
#include <gtest/gtest.h>
#include <optional>
#include <string>
#include <vector>

namespace analogies::test {

struct Outcome {
    int exit_code;
    std::string output;  // stdout and stderr together
};

// The executable under test, as built beside the tests.
std::string analogiesExe();

// `args` as a shell would split them; `prefix` goes before the executable (env settings).
Outcome runCli(const std::string& args, const std::string& prefix = "");
// Any shell command line, with its output.
Outcome runShell(const std::string& command);

// Runs a shell command line with a RAM disk (tmpfs mounted with `options`, as mount(8) takes them:
// "size=1600k", "ro") on `folder`, in a mount namespace of its own: a disk that fills up or that
// cannot be written, while the real one stays as it is. The RAM disk is gone when the command
// ends, so the command copies out what is to be looked at. nullopt where this machine gives no
// mount namespace (it takes root, as in CI).
std::optional<Outcome> runOnRamDisk(const std::string& folder, const std::string& options, const std::string& command);

// A temporary folder for each test, removed afterwards.
class TempFolderTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    // The partial files (`.NAME.partial-...`) in the folder: none once a run has ended.
    std::vector<std::string> partialFiles() const;

    std::filesystem::path dir_;
};

}  // namespace analogies::test

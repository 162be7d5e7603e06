#include "support/cli_runner.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <sys/wait.h>
#include <unistd.h>

namespace analogies::test {

std::string analogiesExe() { return ANALOGIES_EXE; }

Outcome runCli(const std::string& args, const std::string& prefix) {
    return runShell(prefix + " " + analogiesExe() + " " + args);
}

Outcome runShell(const std::string& command_line) {
    const std::string command = command_line + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    std::string output;
    std::array<char, 512> buffer{};
    while (fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

namespace {

// `text` inside a shell's double quotes, read as it is.
std::string doubleQuoted(const std::string& text) {
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"' || c == '$' || c == '`' || c == '\\') quoted += '\\';
        quoted += c;
    }
    return quoted + "\"";
}

}  // namespace

std::optional<Outcome> runOnRamDisk(const std::string& folder, const std::string& options, const std::string& command) {
    std::filesystem::create_directories(folder);
    const std::string mount = "mount -t tmpfs -o " + options + " tmpfs '" + folder + "'";
    if (runShell("unshare -m sh -c " + doubleQuoted(mount)).exit_code != 0) return std::nullopt;
    return runShell("unshare -m sh -c " + doubleQuoted(mount + " && " + command));
}

void TempFolderTest::SetUp() {
    // A parameterised test's name has a '/' ("Test/mkv"): as a path it would make a folder in a
    // folder, and TearDown would leave the outer one behind in /tmp.
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = std::filesystem::temp_directory_path() / ("analogies-cli-" + std::to_string(::getpid()) + "-" + name);
    std::filesystem::create_directories(dir_);
}

void TempFolderTest::TearDown() { std::filesystem::remove_all(dir_); }

std::vector<std::string> TempFolderTest::partialFiles() const {
    std::vector<std::string> found;
    for (const auto& entry : std::filesystem::directory_iterator(dir_))
        if (entry.path().filename().string().find(".partial") != std::string::npos)
            found.push_back(entry.path().filename().string());
    return found;
}

}  // namespace analogies::test

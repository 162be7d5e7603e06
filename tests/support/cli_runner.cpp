#include "support/cli_runner.hpp"

#include <array>
#include <cstdio>
#include <sys/wait.h>
#include <unistd.h>

namespace analogies::test {

Outcome runCli(const std::string& args, const std::string& prefix) {
    return runShell(prefix + " " + std::string(ANALOGIES_EXE) + " " + args);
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

void TempFolderTest::SetUp() {
    dir_ = std::filesystem::temp_directory_path() /
           ("analogies-cli-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
}

void TempFolderTest::TearDown() { std::filesystem::remove_all(dir_); }

}  // namespace analogies::test

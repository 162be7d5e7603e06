// The subcommands of the `analogies` executable. Each returns the process exit code and throws
// UsageError (exit 2) or another std::exception (exit 1) with a one-line message.
#pragma once
#include <string>
#include <vector>

namespace analogies::cli {

int runImage(const std::vector<std::string>& args);
int runVideo(const std::vector<std::string>& args);
int runEval(const std::vector<std::string>& args);
int runLive(const std::vector<std::string>& args);
int runBench(const std::vector<std::string>& args);
int runStyles(const std::vector<std::string>& args);
int runStyle(const std::vector<std::string>& args);
int runLabels(const std::vector<std::string>& args);
int runKeyframes(const std::vector<std::string>& args);
// bench subcommands
int benchCompare(const std::vector<std::string>& args);
int benchQuality(const std::vector<std::string>& args);
int benchVideo(const std::vector<std::string>& args);

}  // namespace analogies::cli

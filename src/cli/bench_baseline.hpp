// A bench run's figures saved as key=value lines (`bench video --save-baseline`), so that a
// later run, or `bench compare`, can give its ratio against them.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace analogies::cli {

struct BenchBaseline {
    std::vector<std::pair<std::string, std::string>> fields;
    std::string text(const std::string& key) const;  // empty where the key is missing
    // Throws IoError where the key is missing or no number.
    double number(const std::string& key) const;
    std::string path;  // where it was read from, for errors
};

// Throws IoError naming the file (and the line) for a file that cannot be read, or a line that
// is no key=value.
BenchBaseline readBenchBaseline(const std::string& path);
void writeBenchBaseline(const std::string& path, const BenchBaseline& baseline);

}  // namespace analogies::cli

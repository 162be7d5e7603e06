#include "cli/bench_baseline.hpp"

#include <fstream>

#include "cli/args.hpp"
#include "io/image_io.hpp"

namespace analogies::cli {

std::string BenchBaseline::text(const std::string& key) const {
    for (const auto& [k, v] : fields)
        if (k == key) return v;
    return {};
}

double BenchBaseline::number(const std::string& key) const {
    const std::string value = text(key);
    if (double n = 0.0; parseDecimal(value, n)) return n;
    throw IoError(path + ": " + key + (value.empty() ? " is missing" : " is no number: '" + value + "'"));
}

BenchBaseline readBenchBaseline(const std::string& path) {
    requireRegularFile(path, "a baseline saved by bench video --save-baseline");
    std::ifstream in(path);
    if (!in) throw IoError(path + ": cannot be read");
    BenchBaseline baseline;
    baseline.path = path;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (line.empty()) continue;
        const size_t eq = line.find('=');
        if (eq == std::string::npos || eq == 0)
            throw IoError(path + ":" + std::to_string(number) + ": not a key=value line (a baseline saved by "
                          "bench video --save-baseline?)");
        baseline.fields.emplace_back(line.substr(0, eq), line.substr(eq + 1));
    }
    baseline.number("median_ms");  // a file with no figure is no baseline
    return baseline;
}

void writeBenchBaseline(const std::string& path, const BenchBaseline& baseline) {
    std::string text;
    for (const auto& [key, value] : baseline.fields) text += key + "=" + value + "\n";
    writeTextFile(path, text);
}

}  // namespace analogies::cli

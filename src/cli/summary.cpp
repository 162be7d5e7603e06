#include "cli/summary.hpp"

#include <algorithm>
#include <cstdio>
#include <sys/resource.h>
#include <unistd.h>

namespace analogies::cli {

Summary summarize(std::vector<double> samples) {
    if (samples.empty()) return {};
    std::sort(samples.begin(), samples.end());
    const size_t n = samples.size();
    const double median = n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
    return {median, samples.front(), samples.back()};
}

std::string shotCutsNote(const std::vector<int>& frames) {
    if (frames.empty()) return "no shot cuts";
    std::string note =
        std::to_string(frames.size()) + (frames.size() == 1 ? " shot cut: frame " : " shot cuts: frames ");
    for (size_t i = 0; i < frames.size(); ++i) note += (i ? ", " : "") + std::to_string(frames[i]);
    return note;
}

std::string summaryHeader(const std::string& unit) {
    char line[128];
    std::snprintf(line, sizeof line, "%-28s %10s %10s %10s", "stage", ("median " + unit).c_str(),
                  ("min " + unit).c_str(), ("max " + unit).c_str());
    return line;
}

std::string summaryRow(const std::string& name, const Summary& s) {
    char line[128];
    std::snprintf(line, sizeof line, "%-28s %10.1f %10.1f %10.1f", name.c_str(), s.median, s.min, s.max);
    return line;
}

double peakRssMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

double currentRssMiB() {
    long pages = 0, resident = 0;
    if (FILE* f = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
        std::fclose(f);
    }
    return resident * (sysconf(_SC_PAGESIZE) / 1024.0) / 1024.0;
}

}  // namespace analogies::cli

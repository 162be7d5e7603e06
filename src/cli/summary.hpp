// Median and spread of repeated measurements, and the process's peak memory, for `bench`.
#pragma once
#include <string>
#include <vector>

namespace analogies::cli {

struct Summary {
    double median = 0.0, min = 0.0, max = 0.0;
};

Summary summarize(std::vector<double> samples);

// "name    median    min    max" with fixed columns.
std::string summaryRow(const std::string& name, const Summary& s);
std::string summaryHeader(const std::string& unit);

// "2 shot cuts: frames 120, 240", "1 shot cut: frame 120" or "no shot cuts", for the commands
// that find them.
std::string shotCutsNote(const std::vector<int>& frames);

// Peak resident set size of this process so far, and the current one, in MiB.
double peakRssMiB();
double currentRssMiB();

}  // namespace analogies::cli

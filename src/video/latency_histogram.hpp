// Latencies over a whole run, in 1 ms bins up to 10 s (longer ones count in the last bin): its
// percentiles to the millisecond in constant memory, however long the run.
#pragma once
#include <array>

namespace analogies {

class LatencyHistogram {
public:
    void add(double ms);
    long count() const { return count_; }
    // The p-quantile (0-1) of what was added, to the millisecond below it; 0 when empty.
    double percentile(double p) const;

private:
    static constexpr int kBins = 10000;
    std::array<long, kBins> bins_{};
    long count_ = 0;
};

}  // namespace analogies

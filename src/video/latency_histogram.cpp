#include "video/latency_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace analogies {

void LatencyHistogram::add(double ms) {
    ++bins_[static_cast<size_t>(std::clamp(std::floor(ms), 0.0, kBins - 1.0))];
    ++count_;
}

double LatencyHistogram::percentile(double p) const {
    if (count_ == 0) return 0.0;
    // The value of rank floor(p (count - 1)) in sorted order, from 0.
    const long rank = static_cast<long>(std::clamp(p, 0.0, 1.0) * static_cast<double>(count_ - 1));
    long seen = 0;
    for (int bin = 0; bin < kBins; ++bin) {
        seen += bins_[bin];
        if (seen > rank) return bin;
    }
    return kBins - 1;
}

}  // namespace analogies

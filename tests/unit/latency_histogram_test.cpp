// The window's whole-run latency figures: percentiles to the millisecond, in constant memory.
#include <gtest/gtest.h>

#include "video/latency_histogram.hpp"

namespace analogies {
namespace {

TEST(LatencyHistogram, PercentilesAreThoseOfTheSortedValuesToTheMillisecond) {
    LatencyHistogram h;
    EXPECT_EQ(h.percentile(0.5), 0.0);
    for (int ms = 100; ms >= 1; --ms) h.add(ms + 0.7);  // any order
    EXPECT_EQ(h.count(), 100);
    EXPECT_EQ(h.percentile(0.0), 1.0);
    EXPECT_EQ(h.percentile(0.5), 50.0);   // rank 49 of 0..99
    EXPECT_EQ(h.percentile(0.95), 95.0);  // rank 94
    EXPECT_EQ(h.percentile(1.0), 100.0);
}

TEST(LatencyHistogram, TheLongestAndNegativeOnesAreKeptAtTheEnds) {
    LatencyHistogram h;
    h.add(-3.0);  // a clock step
    h.add(6e4);   // a minute: past the last bin
    EXPECT_EQ(h.percentile(0.0), 0.0);
    EXPECT_EQ(h.percentile(1.0), 9999.0);
}

}  // namespace
}  // namespace analogies

#include <gtest/gtest.h>

#include "engine/best_match.hpp"
#include "engine/params.hpp"

namespace analogies {
namespace {

// docs/ALGORITHM.md 1, BestMatch step 3: d_coh <= d_app (1 + 2^(l - L) kappa).
TEST(Kappa, FinestLevelUsesOnePlusKappa) {
    EXPECT_FLOAT_EQ(coherenceFactor(2.0f, 4, 4), 3.0f);
    EXPECT_FLOAT_EQ(coherenceFactor(5.0f, 1, 1), 6.0f);
}

TEST(Kappa, EachCoarserLevelHalvesTheKappaTerm) {
    EXPECT_FLOAT_EQ(coherenceFactor(8.0f, 3, 4), 1.0f + 4.0f);
    EXPECT_FLOAT_EQ(coherenceFactor(8.0f, 2, 4), 1.0f + 2.0f);
    EXPECT_FLOAT_EQ(coherenceFactor(8.0f, 1, 4), 1.0f + 1.0f);
}

TEST(Kappa, ZeroKappaTakesCoherenceOnlyWhenItIsNoWorse) {
    EXPECT_FLOAT_EQ(coherenceFactor(0.0f, 1, 5), 1.0f);
    const Match app{10, 4.0f};
    EXPECT_TRUE(preferCoherent(Match{3, 4.0f}, app, 1.0f));
    EXPECT_FALSE(preferCoherent(Match{3, 4.1f}, app, 1.0f));
    EXPECT_TRUE(preferCoherent(Match{3, 11.9f}, app, coherenceFactor(2.0f, 5, 5)));
    EXPECT_FALSE(preferCoherent(Match{-1, 0.0f}, app, 100.0f));
}

}  // namespace
}  // namespace analogies

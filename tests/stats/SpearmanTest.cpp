// Spearman's rho against hand-computed values.

#include "stats/Spearman.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ails::stats {
namespace {

TEST(Spearman, TiesShareTheirAverageRank) {
  EXPECT_EQ(averageRanks({3.0, 1.0, 3.0, 2.0}), (std::vector<double>{3.5, 1.0, 3.5, 2.0}));
}

TEST(Spearman, IsOneForTheSameOrderAndMinusOneForTheReverse) {
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {10, 20, 25, 100}), 1.0);
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
}

TEST(Spearman, MatchesAHandComputedValue) {
  // Ranks (1 2 3 4 5) and (2 1 4 3 5): d^2 = 1+1+1+1+0 = 4, rho = 1 - 6 * 4 / (5 * 24) = 0.8.
  EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}), 0.8, 1e-12);
  // With a tie: x ranks (1 2.5 2.5 4), y ranks (1 2 3 4): Pearson of the ranks = 4.5 / sqrt(4.5 * 5).
  EXPECT_NEAR(spearman({1, 2, 2, 3}, {1, 2, 3, 4}), 4.5 / std::sqrt(4.5 * 5.0), 1e-12);
}

TEST(Spearman, ConstantSamplesGiveZeroAndBadInputThrows) {
  EXPECT_EQ(spearman({1, 1, 1}, {1, 2, 3}), 0.0);
  EXPECT_THROW(spearman({1}, {1}), std::invalid_argument);
  EXPECT_THROW(spearman({1, 2}, {1, 2, 3}), std::invalid_argument);
}

}  // namespace
}  // namespace ails::stats

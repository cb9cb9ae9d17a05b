#include "stats/PairedComparison.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ails::test {
namespace {

using namespace stats;

TEST(StatsPaired, CountsWinsTiesLossesAndSummarisesTheDifferences) {
  // Differences 0, -0.5, 0.5, -1, -3. Wilcoxon on the four non-zero ones: ranks
  // 1.5 1.5 3 4 (a tie, so the normal approximation), W+ = 1.5, variance
  // 7.5 - 6 / 48, z = 3 / sqrt(7.375), p = erfc(z / sqrt 2).
  const PairedComparison c = comparePaired({1, 2, 3, 4, 5}, {1, 1.5, 3.5, 3, 2});
  EXPECT_EQ(c.pairs, 5u);
  EXPECT_EQ(c.wins, 3);
  EXPECT_EQ(c.ties, 1);
  EXPECT_EQ(c.losses, 1);
  EXPECT_DOUBLE_EQ(c.meanDifference, -0.8);
  EXPECT_LE(c.interval.low, -0.8);
  EXPECT_GE(c.interval.high, -0.8);
  EXPECT_GE(c.interval.low, -3);
  EXPECT_LE(c.interval.high, 0.5);
  EXPECT_DOUBLE_EQ(c.wilcoxon.wPlus, 1.5);
  EXPECT_NEAR(c.wilcoxon.pValue, 0.26929413671973673, 1e-12);
}

TEST(StatsPaired, TheToleranceTurnsSmallDifferencesIntoTies) {
  PairedOptions options;
  options.tieTolerance = 0.6;
  const PairedComparison c = comparePaired({1, 2, 3, 4, 5}, {1, 1.5, 3.5, 3, 2}, options);
  EXPECT_EQ(c.wins, 2);
  EXPECT_EQ(c.ties, 3);
  EXPECT_EQ(c.losses, 0);
  EXPECT_EQ(c.wilcoxon.nonZero, 2);
  EXPECT_TRUE(c.wilcoxon.exact);
  EXPECT_DOUBLE_EQ(c.wilcoxon.pValue, 0.5);  // both negative: 2 x 1/4
}

TEST(StatsPaired, RejectsUnpairedSamples) {
  EXPECT_THROW(comparePaired({1, 2}, {1}), std::invalid_argument);
  EXPECT_THROW(comparePaired({}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace ails::test

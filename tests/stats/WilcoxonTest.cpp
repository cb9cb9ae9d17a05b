#include "stats/Wilcoxon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace ails::test {
namespace {

using namespace stats;

// Darwin's Zea mays differences (Fisher, The Design of Experiments, 1935): 15
// untied pairs, W- = 10 + 14 = 24; the exact two-sided p by enumerating all 2^15
// sign patterns is 1352 / 32768.
TEST(StatsWilcoxon, DarwinsDataGiveTheExactTwoSidedP) {
  const WilcoxonResult r = wilcoxonSignedRank({6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75});
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.nonZero, 15);
  EXPECT_DOUBLE_EQ(r.wPlus, 96);
  EXPECT_DOUBLE_EQ(r.wMinus, 24);
  EXPECT_DOUBLE_EQ(r.pValue, 0.041259765625);
}

TEST(StatsWilcoxon, AllOfFivePositiveIsTheSmallestExactP) {
  // Only the all-positive and all-negative patterns of 2^5 are as extreme.
  const WilcoxonResult r = wilcoxonSignedRank({0.3, 1.2, 2.5, 0.7, 4.0});
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.pValue, 2.0 / 32);
}

TEST(StatsWilcoxon, TheDynamicProgramMatchesEnumeration) {
  const int n = 10;
  for (int w = 0; w <= n * (n + 1) / 2; ++w) {
    int atMost = 0;
    for (std::uint32_t signs = 0; signs < (1u << n); ++signs) {
      int sum = 0;
      for (int rank = 1; rank <= n; ++rank)
        if (signs & (1u << (rank - 1))) sum += rank;
      atMost += sum <= w;
    }
    EXPECT_DOUBLE_EQ(exactSignedRankCdf(n, w), atMost / 1024.0) << "w = " << w;
  }
}

TEST(StatsWilcoxon, ZerosAreDroppedAndTiesUseTheNormalApproximation) {
  // Hand computation: the 0 dropped; |d| ranks 1.5 1.5 4 4 4 6 7 8.5 8.5 10 11.5 11.5 13,
  // W+ = 65, W- = 26, n = 13, variance 204.75 - (6 + 24 + 6 + 6) / 48 = 203.875,
  // z = (19.5 - 0.5) / sqrt(203.875), p = erfc(z / sqrt 2).
  const WilcoxonResult r = wilcoxonSignedRank({1, 1, 2, 2, 2, -3, 4, 5, -5, 6, 0, 7, -7, 8});
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.nonZero, 13);
  EXPECT_DOUBLE_EQ(r.wPlus, 65);
  EXPECT_DOUBLE_EQ(r.wMinus, 26);
  EXPECT_NEAR(r.pValue, 0.1832963595461203, 1e-12);
}

TEST(StatsWilcoxon, MoreThanFiftyPairsUseTheNormalApproximation) {
  // d = 1..60, every third negative: W- = 3 + 6 + ... + 60 = 630, W+ = 1200,
  // variance 60 * 61 * 121 / 24, z = (285 - 0.5) / sqrt(variance).
  std::vector<double> d;
  for (int i = 1; i <= 60; ++i) d.push_back(i % 3 ? i : -i);
  const WilcoxonResult r = wilcoxonSignedRank(d);
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.wMinus, 630);
  EXPECT_NEAR(r.pValue, 0.03622649417878664, 1e-12);
}

TEST(StatsWilcoxon, RoundingDoesNotSplitATie) {
  // 0.3 - 0.1 and 0.2 differ in the last bit but are the same difference.
  const WilcoxonResult r = wilcoxonSignedRank({0.3 - 0.1, -0.2, 1.0});
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.wPlus, 1.5 + 3);
  EXPECT_DOUBLE_EQ(r.wMinus, 1.5);
}

TEST(StatsWilcoxon, DifferencesWithinTheToleranceAreZeros) {
  const WilcoxonResult r = wilcoxonSignedRank({0.001, -0.002, 1, 2, 3}, 0.01);
  EXPECT_EQ(r.nonZero, 3);
  EXPECT_DOUBLE_EQ(r.pValue, 2.0 / 8);
}

TEST(StatsWilcoxon, NothingLeftGivesPOne) {
  const WilcoxonResult r = wilcoxonSignedRank({0, 0, 0});
  EXPECT_EQ(r.nonZero, 0);
  EXPECT_DOUBLE_EQ(r.pValue, 1);
}

}  // namespace
}  // namespace ails::test

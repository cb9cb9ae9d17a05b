#include "stats/Bootstrap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace ails::test {
namespace {

using namespace stats;

TEST(StatsBootstrap, QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> sorted{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantileOfSorted(sorted, 0), 1);
  EXPECT_DOUBLE_EQ(quantileOfSorted(sorted, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantileOfSorted(sorted, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantileOfSorted(sorted, 1), 4);
}

TEST(StatsBootstrap, ApproachesTheIdealBootstrapFoundByEnumeration) {
  // All 6^6 equally likely resamples of six values give the ideal bootstrap
  // distribution of the mean; 10,000 random resamples must land near its
  // percentiles (their standard error here is about 0.12).
  const std::vector<double> values{1, 2, 4, 8, 16, 32};
  std::vector<double> allMeans;
  for (int code = 0; code < 46656; ++code) {
    double sum = 0;
    for (int i = 0, c = code; i < 6; ++i, c /= 6) sum += values[c % 6];
    allMeans.push_back(sum / 6);
  }
  std::sort(allMeans.begin(), allMeans.end());
  const Interval interval = bootstrapMeanInterval(values);
  EXPECT_NEAR(interval.low, quantileOfSorted(allMeans, 0.025), 0.5);
  EXPECT_NEAR(interval.high, quantileOfSorted(allMeans, 0.975), 0.5);
}

TEST(StatsBootstrap, TheSeedFixesTheInterval) {
  const std::vector<double> values{0.1, -0.4, 0.25, 0.0, 0.3, -0.05, 0.6};
  const Interval first = bootstrapMeanInterval(values, {10000, 0.95, 7});
  const Interval again = bootstrapMeanInterval(values, {10000, 0.95, 7});
  const Interval other = bootstrapMeanInterval(values, {10000, 0.95, 8});
  EXPECT_EQ(first.low, again.low);
  EXPECT_EQ(first.high, again.high);
  EXPECT_TRUE(first.low != other.low || first.high != other.high);
  EXPECT_LT(first.low, 0.114);  // the mean of the values is 0.114...
  EXPECT_GT(first.high, 0.115);
}

TEST(StatsBootstrap, ConstantValuesGiveAPointInterval) {
  const Interval interval = bootstrapMeanInterval({2.5, 2.5, 2.5});
  EXPECT_DOUBLE_EQ(interval.low, 2.5);
  EXPECT_DOUBLE_EQ(interval.high, 2.5);
}

TEST(StatsBootstrap, RejectsNoValuesAndBadOptions) {
  EXPECT_THROW(bootstrapMeanInterval({}), std::invalid_argument);
  EXPECT_THROW(bootstrapMeanInterval({1.0}, {0, 0.95, 1}), std::invalid_argument);
  EXPECT_THROW(bootstrapMeanInterval({1.0}, {100, 1.0, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace ails::test

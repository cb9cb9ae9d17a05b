#include "solver/AdaptiveControl.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ails::test {
namespace {

using namespace solver;

TEST(DynamicMean, AveragesTheFirstWindowExactlyThenWeighsEachNewValueOneOverTheWindow) {
  DynamicMean mean(3);
  EXPECT_EQ(mean.value(), 0);
  mean.add(1);
  EXPECT_DOUBLE_EQ(mean.value(), 1);
  mean.add(2);
  mean.add(3);
  EXPECT_DOUBLE_EQ(mean.value(), 2);
  mean.add(6);
  EXPECT_DOUBLE_EQ(mean.value(), 2 + (6 - 2) / 3.0);
}

TEST(DynamicMean, AWindowBelowOneIsOne) {
  for (int window : {0, -4}) {
    DynamicMean mean(window);
    mean.add(5);
    mean.add(9);
    EXPECT_DOUBLE_EQ(mean.value(), 9) << window;
  }
}

TEST(GeometricDecay, ReachesItsTargetAfterTheExpectedIterationsAndStaysThere) {
  GeometricDecay decay(30, 15);
  EXPECT_DOUBLE_EQ(decay.value(), 30);
  for (int i = 0; i < 50; ++i) decay.step(100);
  EXPECT_NEAR(decay.value(), 30 * std::sqrt(0.5), 1e-9);  // half way, geometrically
  for (int i = 0; i < 50; ++i) decay.step(100);
  EXPECT_NEAR(decay.value(), 15, 1e-9);
  for (int i = 0; i < 100; ++i) decay.step(100);
  EXPECT_DOUBLE_EQ(decay.value(), 15);
}

TEST(GeometricDecay, GrowsTowardsALargerTargetAndTakesAtLeastOneIteration) {
  GeometricDecay growth(0.5, 2);
  growth.step(2);
  EXPECT_NEAR(growth.value(), 1, 1e-12);
  growth.step(2);
  growth.step(2);
  EXPECT_DOUBLE_EQ(growth.value(), 2);
  GeometricDecay immediate(1, 0.01);
  immediate.step(0);  // an expected iteration count below one
  EXPECT_DOUBLE_EQ(immediate.value(), 0.01);
}

TEST(OmegaControl, StartsClampedBetweenOneAndTwoFewerThanTheCustomers) {
  EXPECT_EQ(OmegaControl(30, 5, 100).omega(), 30);
  EXPECT_EQ(OmegaControl(500, 5, 100).omega(), 98);
  EXPECT_EQ(OmegaControl(0, 5, 100).omega(), 1);
  EXPECT_EQ(OmegaControl(30, 5, 2).omega(), 1);
  EXPECT_EQ(OmegaControl(7.9, 5, 100).omega(), 7);
}

TEST(OmegaControl, ScalesByReferenceOverMeanDistanceEveryGammaUses) {
  OmegaControl omega(10, 3, 100);
  omega.record(4, 2);
  omega.record(4, 2);
  EXPECT_DOUBLE_EQ(omega.value(), 10);
  omega.record(4, 2);
  EXPECT_DOUBLE_EQ(omega.value(), 5);  // the searches moved twice as far as wanted
  // The mean distance of the last gamma uses now goes 4 -> 3 -> 7/3 -> 17/9.
  omega.record(1, 2);
  omega.record(1, 2);
  EXPECT_DOUBLE_EQ(omega.value(), 5);
  omega.record(1, 2);
  EXPECT_DOUBLE_EQ(omega.value(), 5 * 2 / (17 / 9.0));
}

TEST(OmegaControl, StaysWithinItsBoundsWhateverTheDistances) {
  OmegaControl omega(50, 1, 100);
  omega.record(0, 30);  // no distance at all: as large as allowed, not infinite
  EXPECT_EQ(omega.omega(), 98);
  for (int i = 0; i < 20; ++i) omega.record(1e6, 1);
  EXPECT_EQ(omega.omega(), 1);
}

TEST(AcceptanceCriterion, AcceptsUpToTheBestPlusEtaOfTheWayToTheMean) {
  AcceptanceCriterion acceptance(0.5, 0.5, 1000);  // eta fixed at 0.5
  EXPECT_TRUE(acceptance.accept(100, 1e6));        // the first is its own threshold
  EXPECT_FALSE(acceptance.accept(200, 1e6));       // mean 150: threshold 125
  EXPECT_TRUE(acceptance.accept(110, 1e6));        // mean 136.7: threshold 118.3
  EXPECT_FALSE(acceptance.accept(120, 1e6));       // mean 132.5: threshold 116.25
  EXPECT_TRUE(acceptance.accept(99, 1e6));         // below every cost so far: below the mean too
}

TEST(AcceptanceCriterion, EtaDecaysFromItsMaximumToItsMinimum) {
  AcceptanceCriterion acceptance(0.01, 1.0, 30);
  EXPECT_DOUBLE_EQ(acceptance.eta(), 1.0);
  for (int i = 0; i < 200; ++i) acceptance.accept(1000 - i, 200);
  EXPECT_NEAR(acceptance.eta(), 0.01, 1e-9);
  // At its minimum eta leaves the threshold within 1% of the way from the best to the mean (about 801.2 here).
  EXPECT_FALSE(acceptance.accept(900, 200));
  EXPECT_TRUE(acceptance.accept(801, 200));
}

// The best cost counts for its window of gamma iterations and the next one: windows are iterations [1], [2, 3],
// [4, 5]... for gamma 2. With eta 0.5 a cost of 85 passes once the 50 of iteration 1 is forgotten.
TEST(AcceptanceCriterion, ForgetsABestOlderThanTheLastWindow) {
  AcceptanceCriterion remembering(0.5, 0.5, 2);
  remembering.accept(50, 1e6);
  remembering.accept(100, 1e6);
  EXPECT_FALSE(remembering.accept(85, 1e6));  // best 50, mean 80: threshold 65
  AcceptanceCriterion forgetting(0.5, 0.5, 2);
  forgetting.accept(50, 1e6);
  forgetting.accept(100, 1e6);
  forgetting.accept(100, 1e6);
  EXPECT_TRUE(forgetting.accept(85, 1e6));  // best 85, mean 86.25: threshold 85.6
}

}  // namespace
}  // namespace ails::test

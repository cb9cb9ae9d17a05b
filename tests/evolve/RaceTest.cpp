// Racing: who leaves, when, and who never does.

#include "evolve/Race.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ails::evolve {
namespace {

TEST(Race, AContenderWorseOnEveryBlockLeavesOnceTheTestSeesIt) {
  Race race({1, 2}, {}, 0.05, 2);
  // Worse by 1 + 0.01 b on block b: the exact two-sided p of n positive untied differences is 2 / 2^n, under
  // 0.05 from n = 6.
  for (int block = 0; block < 5; ++block) race.addBlock({{1, 1.0}, {2, 2.0 + block * 0.01}});
  EXPECT_EQ(race.running(), (std::vector<long long>{1, 2}));
  race.addBlock({{1, 1.0}, {2, 2.05}});
  EXPECT_EQ(race.running(), (std::vector<long long>{1}));
  EXPECT_EQ(race.entrants()[1].leftAfter, 6);
  EXPECT_NEAR(race.entrants()[1].pAgainstLeader, 2.0 / 64, 1e-12);
  race.addBlock({{1, 1.0}});  // only those still in run on
  EXPECT_EQ(race.blocks(), 7);
  EXPECT_EQ(race.entrants()[1].gaps.size(), 6u);
}

TEST(Race, NoTestBeforeTheFirstTestBlock) {
  Race race({1, 2}, {}, 0.05, 8);
  for (int block = 0; block < 7; ++block) race.addBlock({{1, 1.0 + block}, {2, 9.0 + block}});
  EXPECT_EQ(race.running().size(), 2u);
  race.addBlock({{1, 1.0}, {2, 9.0}});
  EXPECT_EQ(race.running().size(), 1u);
}

TEST(Race, ReferencesStayWhateverTheyScoreAndMayLead) {
  Race race({1, 2}, {10}, 0.05, 1);
  for (int block = 0; block < 8; ++block)
    race.addBlock({{1, 3.0 + block}, {2, 3.0 + block + (block % 2 ? 0.1 : -0.1)}, {10, 1.0 + block}});
  // The reference leads and both contenders are significantly worse: they leave, it stays.
  EXPECT_EQ(race.running(), (std::vector<long long>{10}));
  EXPECT_EQ(race.leader(), 10);
  EXPECT_EQ(race.bestContender(), 0);

  Race worseReference({1}, {10}, 0.05, 1);
  for (int block = 0; block < 8; ++block) worseReference.addBlock({{1, 1.0 + block}, {10, 5.0 + block}});
  EXPECT_EQ(worseReference.running(), (std::vector<long long>{1, 10}));
  EXPECT_EQ(worseReference.bestContender(), 1);
}

TEST(Race, ContendersThatAlternateStayIn) {
  Race race({1, 2}, {}, 0.05, 1);
  for (int block = 0; block < 20; ++block)
    race.addBlock({{1, block % 2 ? 1.0 : 2.0}, {2, block % 2 ? 2.0 : 1.0 + 1e-3 * block}});
  EXPECT_EQ(race.running().size(), 2u);
}

TEST(Race, ARunningEntrantWithoutAResultIsAnError) {
  Race race({1, 2}, {}, 0.05, 1);
  EXPECT_THROW(race.addBlock({{1, 1.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace ails::evolve

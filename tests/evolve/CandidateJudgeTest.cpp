#include "evolve/CandidateJudge.h"
#include "evolve/Evolution.h"
#include "tests/evolve/JudgeTestSupport.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace evolve;

std::string diagnosticsOf(const CandidateJudge& judge) { return judge.record().diagnostics; }

TEST(CandidateJudge, TakesTheRunsInJobOrderWhateverOrderTheyArriveIn) {
  const JudgeSetting setting;
  CandidateJudge judge = setting.judge(1);
  judge.add(setting.run(1, 2, 3.0));
  EXPECT_EQ(judge.used(), 0);
  EXPECT_EQ(judge.unused(), 1);
  judge.add(setting.run(1, 0, 1.0));
  EXPECT_EQ(judge.used(), 1);
  EXPECT_TRUE(judge.has(2));
  EXPECT_FALSE(judge.has(1));
  judge.add(setting.run(1, 1, 2.0));
  EXPECT_EQ(judge.used(), 3);
  EXPECT_FALSE(judge.settled());
  judge.add(setting.run(1, 3, 6.0));
  ASSERT_TRUE(judge.settled());
  EXPECT_EQ(judge.record().status, CandidateStatus::Evaluated);
  ASSERT_TRUE(judge.record().fitness);
  EXPECT_DOUBLE_EQ(*judge.record().fitness, 3.0);
  EXPECT_EQ(judge.unused(), 0);
}

TEST(CandidateJudge, ARepeatedRunDoesNotCountTwice) {
  const JudgeSetting setting;
  CandidateJudge judge = setting.judge(1);
  judge.add(setting.run(1, 0, 1.0));
  judge.add(setting.run(1, 0, 100.0));
  for (int job = 1; job < 4; ++job) judge.add(setting.run(1, job, 1.0));
  ASSERT_TRUE(judge.record().fitness);
  EXPECT_DOUBLE_EQ(*judge.record().fitness, 1.0);
}

TEST(CandidateJudge, AFaultDisqualifiesOnceTheRunsBeforeItAreIn) {
  const JudgeSetting setting;
  CandidateJudge judge = setting.judge(1);
  EvaluationRecord faulty = setting.run(1, 1, 0.5);
  faulty.result.faults.calls = 10;
  faulty.result.faults.faultedCalls = 2;
  faulty.result.lastFault = "candidate-1.rh:3:7: R2 index out of range";
  judge.add(faulty);
  EXPECT_FALSE(judge.settled()) << "a verdict on run 1 before run 0 is in";
  judge.add(setting.run(1, 0, 0.5));
  ASSERT_TRUE(judge.settled());
  EXPECT_EQ(judge.record().status, CandidateStatus::Faulty);
  EXPECT_FALSE(judge.record().fitness);
  EXPECT_EQ(judge.used(), 2);
  EXPECT_NE(diagnosticsOf(judge).find("X-n101-k25 seed 2"), std::string::npos) << diagnosticsOf(judge);
  EXPECT_NE(diagnosticsOf(judge).find("2 faulted and 0 short selections of 10 calls"), std::string::npos);
  EXPECT_NE(diagnosticsOf(judge).find(faulty.result.lastFault), std::string::npos);
  judge.add(setting.run(1, 2, 0.5));
  EXPECT_FALSE(judge.has(2)) << "a run after the verdict is taken";
}

TEST(CandidateJudge, AFailedRunIsAFaultWithItsError) {
  const JudgeSetting setting;
  CandidateJudge judge = setting.judge(1);
  EvaluationRecord failed = setting.run(1, 0, 0.5);
  failed.result.error = "the checker rejected the solution: customer 7 is not visited";
  judge.add(failed);
  EXPECT_EQ(judge.record().status, CandidateStatus::Faulty);
  EXPECT_EQ(diagnosticsOf(judge), "X-n101-k25 seed 1: " + failed.result.error);
}

TEST(CandidateJudge, TheSameSearchOnTheFirstInstanceAsAnEarlierCandidateIsADuplicate) {
  JudgeSetting setting;
  const EvaluationRecord first = setting.run(1, 0, 1.0), second = setting.run(1, 1, 2.0);
  setting.earlier[trajectoryKey({&first.result, &second.result})] = 7;
  CandidateJudge judge = setting.judge(1);
  judge.add(first);
  EXPECT_FALSE(judge.settled());
  judge.add(second);
  ASSERT_TRUE(judge.settled());
  EXPECT_EQ(judge.record().status, CandidateStatus::Duplicate);
  EXPECT_EQ(judge.record().duplicateOf, 7);
  EXPECT_EQ(judge.used(), 2);

  CandidateJudge other = setting.judge(2);
  EvaluationRecord elsewhere = second;
  elsewhere.result.iterationOfBest += 1;  // the same cost found at another iteration: another search
  other.add(first);
  other.add(elsewhere);
  EXPECT_FALSE(other.settled());
}

TEST(CandidateJudge, TrajectoryKeysTellSearchesApartByCostAndIterationOfTheBest) {
  JobResult a;
  a.cost = 27591.25;
  a.iterationOfBest = 40;
  JobResult sameSearch = a;
  sameSearch.seconds = 9;  // timings do not make a search different
  JobResult otherCost = a, otherIteration = a;
  otherCost.cost += 0.001;
  otherIteration.iterationOfBest = 41;
  EXPECT_EQ(trajectoryKey({&a, &a}), trajectoryKey({&sameSearch, &a}));
  EXPECT_NE(trajectoryKey({&a, &a}), trajectoryKey({&otherCost, &a}));
  EXPECT_NE(trajectoryKey({&a, &a}), trajectoryKey({&a, &otherIteration}));
}

// The paper's rule: with the floor at 1 the stopping probability min(p + 0.1, max(p, excess)) is at least 1: every
// check stops.
TEST(CandidateJudge, StopsEarlyAfterTheFirstInstanceWhenWorseThanTheWorstMember) {
  JudgeSetting setting;
  setting.config.earlyStopRule = EarlyStopRule::Paper;
  setting.config.earlyStopFloor = 1.0;
  setting.setWorst({1.0, 1.0, 1.0, 1.0});
  CandidateJudge judge = setting.judge(1);
  judge.add(setting.run(1, 3, 3.0));
  judge.add(setting.run(1, 0, 3.0));
  EXPECT_FALSE(judge.settled()) << "one unlucky run must not decide";
  judge.add(setting.run(1, 1, 3.0));
  ASSERT_TRUE(judge.settled());
  EXPECT_EQ(judge.record().status, CandidateStatus::EarlyStopped);
  EXPECT_FALSE(judge.record().fitness);
  EXPECT_EQ(judge.used(), 2);
  EXPECT_EQ(judge.unused(), 1);
  EXPECT_DOUBLE_EQ(judge.unusedCpuSeconds(), 1.0);
  EXPECT_NE(diagnosticsOf(judge).find("stopped after 2 of 4 runs: mean gap 3.000%, worst member #99 had 1.000%"),
            std::string::npos)
      << diagnosticsOf(judge);
}

TEST(CandidateJudge, DoesNotStopACandidateAsGoodAsTheWorstMemberOrWithEarlyStoppingOff) {
  JudgeSetting setting;
  setting.config.earlyStopRule = EarlyStopRule::Paper;
  setting.config.earlyStopFloor = 1.0;
  setting.setWorst({1.0, 1.0, 1.0, 1.0});
  CandidateJudge asGood = setting.judge(1);
  for (int job = 0; job < 4; ++job) asGood.add(setting.run(1, job, 1.0));
  EXPECT_EQ(asGood.record().status, CandidateStatus::Evaluated);

  setting.config.earlyStop = false;
  CandidateJudge worse = setting.judge(2);
  for (int job = 0; job < 4; ++job) worse.add(setting.run(2, job, 5.0));
  EXPECT_EQ(worse.record().status, CandidateStatus::Evaluated);
}

TEST(CandidateJudge, TheLastRunGivesAFitnessNotAStop) {
  JudgeSetting setting;
  setting.config.earlyStopRule = EarlyStopRule::Paper;
  setting.config.earlyStopFloor = 1.0;
  setting.setWorst({1.0, 1.0, 1.0, 1.0});
  CandidateJudge judge = setting.judge(1);
  for (int job = 0; job < 3; ++job) judge.add(setting.run(1, job, 1.0));
  judge.add(setting.run(1, 3, 101.0));
  EXPECT_EQ(judge.record().status, CandidateStatus::Evaluated);
  ASSERT_TRUE(judge.record().fitness);
  EXPECT_DOUBLE_EQ(*judge.record().fitness, 26.0);
}

// The share of candidates stopped at the first check (after jobs 0 and 1), over many early-stop seeds.
double shareStopped(JudgeSetting& setting, double gap) {
  const int candidates = 4000;
  int stopped = 0;
  for (int id = 1; id <= candidates; ++id) {
    CandidateJudge judge = setting.judge(id, 1000 + id);
    judge.add(setting.run(id, 0, gap));
    judge.add(setting.run(id, 1, gap));
    stopped += judge.record().status == CandidateStatus::EarlyStopped;
  }
  return static_cast<double>(stopped) / candidates;
}

TEST(CandidateJudge, StopsWithTheProbabilityOfThePaper) {
  JudgeSetting setting;
  setting.config.earlyStopRule = EarlyStopRule::Paper;
  setting.setWorst({1.0, 1.0, 1.0, 1.0});                // floor p = 0.5 by default
  EXPECT_NEAR(shareStopped(setting, 1.2), 0.5, 0.03);    // excess 0.2: p
  EXPECT_NEAR(shareStopped(setting, 1.55), 0.55, 0.03);  // excess 0.55
  EXPECT_NEAR(shareStopped(setting, 6.0), 0.6, 0.03);    // excess 5: at most p + 0.1
  EXPECT_EQ(shareStopped(setting, 6.0), shareStopped(setting, 6.0)) << "the draws depend on the seed alone";
}

// The paired test with one seed, so that each of the 4 runs is an instance (2 seen at least).
JudgeSetting& pairedTestSetting(JudgeSetting& setting, const std::vector<double>& worst, double z, int minRuns) {
  setting.config.seeds = {1};
  setting.config.earlyStopRule = EarlyStopRule::PairedTest;
  setting.config.earlyStopMinRuns = minRuns;
  setting.config.earlyStopZ = z;
  setting.setWorst(worst);
  return setting;
}

CandidateStatus pairedTestVerdict(const std::vector<double>& worst, const std::vector<double>& gaps, double z = 2.0,
                                  int minRuns = 2) {
  JudgeSetting setting;
  pairedTestSetting(setting, worst, z, minRuns);
  CandidateJudge judge = setting.judge(1);
  for (int job = 0; job < static_cast<int>(gaps.size()); ++job) judge.add(setting.run(1, job, gaps[job]));
  return judge.settled() ? judge.record().status : CandidateStatus::Pending;
}

TEST(CandidateJudge, ThePairedTestStopsWhenEvenAnOptimisticFinalMeanIsWorse) {
  // Differences 1.0, 1.2: predicted final difference 1.1, at least 1.1 - 2 x 0.141 x 2 / 4 = 0.96.
  EXPECT_EQ(pairedTestVerdict({1.0, 3.0, 2.0, 2.0}, {2.0, 4.2}), CandidateStatus::EarlyStopped);
  // Worse by the same mean, but differences 3.0, -0.8, 0.0: the remaining instance may make up for it.
  EXPECT_EQ(pairedTestVerdict({1.0, 3.0, 2.0, 2.0}, {4.0, 2.2, 2.0}), CandidateStatus::Pending);
  // A large spread between instances cancels in the differences.
  EXPECT_EQ(pairedTestVerdict({0.1, 9.0, 2.0, 2.0}, {0.3, 9.3}), CandidateStatus::EarlyStopped);
}

TEST(CandidateJudge, ThePairedTestWaitsForItsMinimumOfRunsAndItsMargin) {
  EXPECT_EQ(pairedTestVerdict({1.0, 1.0, 1.0, 1.0}, {5.0, 5.0}, 2.0, 3), CandidateStatus::Pending);
  EXPECT_EQ(pairedTestVerdict({1.0, 1.0, 1.0, 1.0}, {5.0, 5.0, 5.0}, 2.0, 3), CandidateStatus::EarlyStopped);
  // At z = 20 the optimistic final difference of 1.0, 1.2 is 1.1 - 20 x 0.0707 < 0.
  EXPECT_EQ(pairedTestVerdict({1.0, 3.0, 2.0, 2.0}, {2.0, 4.2}, 20.0), CandidateStatus::Pending);
  // Better than the worst member: never stopped, however consistently.
  EXPECT_EQ(pairedTestVerdict({3.0, 3.0, 3.0, 3.0}, {1.0, 1.0, 1.0, 1.0}), CandidateStatus::Evaluated);
}

TEST(CandidateJudge, ThePairedTestNeedsTwoWholeInstances) {
  // Two seeds, two instances: the first instance alone is never enough.
  JudgeSetting setting;
  setting.config.earlyStopRule = EarlyStopRule::PairedTest;
  setting.config.earlyStopMinRuns = 2;
  setting.setWorst({1.0, 1.0, 1.0, 1.0});
  CandidateJudge judge = setting.judge(1);
  for (int job = 0; job < 4; ++job) judge.add(setting.run(1, job, 9.0));
  EXPECT_EQ(judge.record().status, CandidateStatus::Evaluated);
}

TEST(CandidateJudge, ThePairedTestSaysWhatItPredicted) {
  JudgeSetting setting;
  pairedTestSetting(setting, {1.0, 3.0, 2.0, 2.0}, 2.0, 2);
  CandidateJudge judge = setting.judge(1);
  judge.add(setting.run(1, 0, 2.0));
  judge.add(setting.run(1, 1, 4.2));
  EXPECT_NE(diagnosticsOf(judge).find("stopped after 2 of 4 runs: mean gap 3.100%, worst member #99 had 2.000% on "
                                      "them; predicted final mean 1.100 points worse, at least 0.959 (z = 2.0)"),
            std::string::npos)
      << diagnosticsOf(judge);
}

}  // namespace
}  // namespace ails::test

// Jobs 0 and 1 are on X-n101-k25 (the first instance's seeds, which every verdict needs), jobs 2 and 3 on the
// larger X-n148-k46.

#include "evolve/Evolution.h"
#include "evolve/RunQueue.h"
#include "tests/evolve/JudgeTestSupport.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace ails::test {
namespace {

using namespace evolve;

using CandidateJob = std::pair<long long, int>;  // candidate, job

const auto kSource = std::make_shared<const CandidateSource>(CandidateSource{"c.rh", "ruin c() {\n}\n"});

// Every run the queue hands out until it has none, in order.
std::vector<CandidateJob> handOutAll(RunQueue& queue) {
  std::vector<CandidateJob> runs;
  while (const auto task = queue.next()) runs.emplace_back(task->candidate, task->job);
  return runs;
}

TEST(RunQueue, RunsEveryVerdictNeedsGoBeforeRunsAheadOfAVerdict) {
  const JudgeSetting setting;
  RunQueue queue(setting.training);
  queue.add(setting.judge(1), 11, kSource);
  queue.add(setting.judge(2), 12, kSource);
  // Candidate 1's job 2 waits for the verdict on jobs 0 and 1, its job 3 for that on job 2 as well.
  EXPECT_EQ(handOutAll(queue),
            (std::vector<CandidateJob>{{1, 0}, {1, 1}, {2, 0}, {2, 1}, {1, 2}, {2, 2}, {1, 3}, {2, 3}}));
}

TEST(RunQueue, AmongRunsNeededAlikeTheLargestInstanceGoesFirst) {
  const JudgeSetting setting;
  RunQueue queue(setting.training);
  queue.add(setting.judge(1), 11, kSource);
  CandidateJudge second = setting.judge(2);
  second.add(setting.run(2, 0, 1.0));
  second.add(setting.run(2, 1, 1.0));
  queue.add(std::move(second), 12, kSource);
  // Candidate 2's job 2 is needed as surely as candidate 1's first runs, and on the larger instance.
  EXPECT_EQ(handOutAll(queue), (std::vector<CandidateJob>{{2, 2}, {1, 0}, {1, 1}, {1, 2}, {2, 3}, {1, 3}}));
}

TEST(RunQueue, ARunBecomesCertainWhenTheRunsBeforeItAreIn) {
  const JudgeSetting setting;
  RunQueue queue(setting.training);
  queue.add(setting.judge(1), 11, kSource);
  queue.add(setting.judge(2), 12, kSource);
  EXPECT_EQ(queue.next()->job, 0);
  EXPECT_EQ(queue.next()->job, 1);
  queue.judge(1)->add(setting.run(1, 0, 1.0));
  queue.judge(1)->add(setting.run(1, 1, 1.0));
  const auto task = queue.next();
  ASSERT_TRUE(task);
  // Before candidate 2's job 0, which is on the smaller instance.
  EXPECT_EQ(CandidateJob(task->candidate, task->job), CandidateJob(1, 2));
}

TEST(RunQueue, HandsOutNoRunTheJudgeAlreadyHas) {
  const JudgeSetting setting;
  RunQueue queue(setting.training);
  CandidateJudge resumed = setting.judge(1);
  resumed.add(setting.run(1, 2, 1.0));
  resumed.add(setting.run(1, 0, 1.0));
  queue.add(std::move(resumed), 11, kSource);
  EXPECT_EQ(handOutAll(queue), (std::vector<CandidateJob>{{1, 1}, {1, 3}}));
}

TEST(RunQueue, ALostRunIsHandedOutAgainFirst) {
  const JudgeSetting setting;
  RunQueue queue(setting.training);
  queue.add(setting.judge(1), 11, kSource);
  const auto first = queue.next(), second = queue.next();
  ASSERT_TRUE(first && second);
  queue.handBack(*first);
  const auto again = queue.next();
  ASSERT_TRUE(again);
  EXPECT_EQ(again->job, first->job);
  // A run whose result is in is not lost, whatever the runner says.
  queue.judge(1)->add(setting.run(1, second->job, 1.0));
  queue.handBack(*second);
  EXPECT_EQ(handOutAll(queue), (std::vector<CandidateJob>{{1, 2}, {1, 3}}));
}

TEST(RunQueue, ASettledCandidateGetsNoMoreRuns) {
  const JudgeSetting setting;
  RunQueue queue(setting.training);
  queue.add(setting.judge(1), 11, kSource);
  queue.add(setting.judge(2), 12, kSource);
  ASSERT_EQ(queue.next()->candidate, 1);
  EvaluationRecord faulty = setting.run(1, 0, 1.0);
  faulty.result.error = "rejected";
  queue.judge(1)->add(faulty);
  ASSERT_TRUE(queue.judge(1)->settled());
  EXPECT_EQ(handOutAll(queue), (std::vector<CandidateJob>{{2, 0}, {2, 1}, {2, 2}, {2, 3}}));
  EXPECT_FALSE(queue.next());
}

TEST(RunQueue, ATaskCarriesTheCandidatesHashAndSource) {
  const JudgeSetting setting;
  RunQueue queue(setting.training);
  queue.add(setting.judge(5), 0xfeedULL, kSource);
  const auto task = queue.next();
  ASSERT_TRUE(task);
  EXPECT_EQ(task->candidate, 5);
  EXPECT_EQ(task->programHash, 0xfeedULL);
  EXPECT_EQ(task->source, kSource);
  EXPECT_NE(queue.judge(5), nullptr);
  EXPECT_EQ(queue.judge(6), nullptr);
}

}  // namespace
}  // namespace ails::test

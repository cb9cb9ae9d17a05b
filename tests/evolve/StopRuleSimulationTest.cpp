// Early-stop rules judged again on a run whose candidates were all evaluated in full.

#include "evolve/StopRuleSimulation.h"

#include "tests/evolve/EvolveTestSupport.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace evolve;

// A run on 4 instances, one seed, evaluated in full.
EvolveConfig fullRunConfig() {
  EvolveConfig c;
  for (const char* name : {"a", "b", "c", "d"}) c.instances.push_back({name, std::string(name) + ".vrp", 100});
  c.seeds = {1};
  c.earlyStop = false;
  return c;
}

long long addCandidate(Archive& archive, int generation, int slot, CandidateStatus status,
                       const std::vector<double>& gaps) {
  CandidateRecord c;
  c.generation = generation;
  c.slot = slot;
  c.op = generation == 0 ? "seed" : "O1";
  c.status = status;
  double sum = 0;
  for (double g : gaps) sum += g;
  if (status == CandidateStatus::Evaluated) c.fitness = sum / static_cast<double>(gaps.size());
  const long long id = archive.insertCandidate(c);
  for (int job = 0; job < static_cast<int>(gaps.size()); ++job) {
    EvaluationRecord r{id, job, std::string(1, static_cast<char>('a' + job)), 1, {}};
    r.result.gap = gaps[job];
    archive.insertEvaluation(r);
  }
  return id;
}

TEST(StopRuleSimulation, CountsTheStopsAndTheStoppedCandidatesThatBeatTheWorstMember) {
  Archive archive = Archive::create(freshPath("stop-rules.sqlite"), toJson(fullRunConfig()));
  const long long best = addCandidate(archive, 0, 0, CandidateStatus::Evaluated, {1, 1, 1, 1});
  const long long worst = addCandidate(archive, 0, 1, CandidateStatus::Evaluated, {2, 2, 2, 2});
  archive.savePopulation(0, {best, worst});
  addCandidate(archive, 1, 0, CandidateStatus::Evaluated, {5, 5, 5, 5});  // worse throughout: a true stop
  // Worse on the first two instances, better in the end (1.75 against 2): a false stop.
  const long long lateBloomer = addCandidate(archive, 1, 1, CandidateStatus::Evaluated, {3, 3, 0.5, 0.5});
  addCandidate(archive, 1, 2, CandidateStatus::Evaluated, {1.5, 1.5, 1.5, 1.5});  // better: never stopped
  addCandidate(archive, 1, 3, CandidateStatus::Faulty, {9});                      // not evaluated in full: not judged
  archive.savePopulation(1, {best, lateBloomer});

  EvolveConfig rule;
  rule.earlyStopRule = EarlyStopRule::PairedTest;
  rule.earlyStopMinRuns = 2;
  rule.earlyStopZ = 2.0;
  const StopRuleOutcome outcome = simulateStopRule(archive, rule);
  EXPECT_EQ(outcome.judged, 3);
  EXPECT_EQ(outcome.stopped, 2);
  EXPECT_EQ(outcome.falseStops, 1);
  EXPECT_DOUBLE_EQ(outcome.falseStopRate(), 0.5);
  EXPECT_EQ(outcome.runs, 12);
  EXPECT_EQ(outcome.runsUsed, 2 + 2 + 4);
  EXPECT_DOUBLE_EQ(outcome.saving(), 1.0 - 8.0 / 12.0);

  rule.earlyStopMinRuns = 4;  // never before the last run: nothing stops
  EXPECT_EQ(simulateStopRule(archive, rule).stopped, 0);
}

}  // namespace
}  // namespace ails::test

#pragma once
// What a CandidateJudge (and a RunQueue of them) judges by, for their unit
// tests: the training set of X-n101-k25 then the larger X-n148-k46 with seeds
// 1 and 2, so that jobs 0 and 1 are the first instance's; by default no
// worst population member and no earlier searches.

#include "evolve/CandidateJudge.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace ails::test {

struct JudgeSetting {
  JudgeSetting();
  JudgeSetting(const JudgeSetting&) = delete;  // the judges keep references into it
  JudgeSetting& operator=(const JudgeSetting&) = delete;

  // A pending candidate `id` judged in this setting.
  evolve::CandidateJudge judge(long long id, std::uint64_t earlyStopSeed = 1) const;
  // Run `job` of `candidate` with this gap (%), fault free.
  evolve::EvaluationRecord run(long long candidate, int job, double gap) const;
  // Makes the population's worst member one with these gaps on jobs 0, 1, ...
  void setWorst(const std::vector<double>& gaps);

  evolve::EvolveConfig config;
  const evolve::TrainingSet& training;
  std::optional<evolve::CandidateRecord> worst;
  std::vector<evolve::EvaluationRecord> worstRuns;
  evolve::Trajectories earlier;
};

}  // namespace ails::test

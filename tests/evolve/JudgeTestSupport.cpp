#include "tests/evolve/JudgeTestSupport.h"

#include "evolve/Evolution.h"

#include <string>

namespace ails::test {

namespace {

std::vector<evolve::TrainingInstance> bundledInstances() {
  std::vector<evolve::TrainingInstance> instances;
  for (const char* name : {"X-n101-k25", "X-n148-k46"})
    instances.push_back({name, std::string(AILS_INSTANCES_DIR) + "/" + name + ".vrp", 1.0});
  return instances;
}

const evolve::TrainingSet& bundledTraining() {
  static const evolve::TrainingSet training(bundledInstances(), {1, 2});
  return training;
}

}  // namespace

JudgeSetting::JudgeSetting() : training(bundledTraining()) {
  config.instances = bundledInstances();
  config.seeds = {1, 2};
}

evolve::CandidateJudge JudgeSetting::judge(long long id, std::uint64_t earlyStopSeed) const {
  evolve::CandidateRecord candidate;
  candidate.id = id;
  candidate.status = evolve::CandidateStatus::Pending;
  const evolve::JudgeContext context{config, static_cast<int>(training.jobs().size()), worst ? &*worst : nullptr,
                                     worstRuns, earlier};
  return evolve::CandidateJudge(candidate, context, earlyStopSeed);
}

evolve::EvaluationRecord JudgeSetting::run(long long candidate, int job, double gap) const {
  const evolve::Job& j = training.jobs().at(job);
  evolve::EvaluationRecord r{candidate, job, training.describe(j.instance).name, j.seed, {}};
  r.result.gap = gap;
  r.result.cost = 1000 + gap;
  r.result.iterations = 100;
  r.result.iterationOfBest = 50;
  r.result.cpuSeconds = 1;
  return r;
}

void JudgeSetting::setWorst(const std::vector<double>& gaps) {
  worst.emplace();
  worst->id = 99;
  worst->status = evolve::CandidateStatus::Evaluated;
  worstRuns.clear();
  for (int job = 0; job < static_cast<int>(gaps.size()); ++job) worstRuns.push_back(run(99, job, gaps[job]));
}

}  // namespace ails::test

#include "evolve/StopRuleSimulation.h"

#include "evolve/CandidateJudge.h"
#include "evolve/Evolution.h"

#include <map>

namespace ails::evolve {

StopRuleOutcome simulateStopRule(const Archive& archive, const EvolveConfig& rule) {
  EvolveConfig config = configFromJson(archive.config());
  config.earlyStop = true;
  config.earlyStopRule = rule.earlyStopRule;
  config.earlyStopMinRuns = rule.earlyStopMinRuns;
  config.earlyStopZ = rule.earlyStopZ;
  config.earlyStopFloor = rule.earlyStopFloor;
  const int jobs = static_cast<int>(config.instances.size() * config.seeds.size());

  std::map<long long, CandidateRecord> byId;
  for (auto& c : archive.candidates()) byId[c.id] = c;
  const Trajectories noEarlier;
  StopRuleOutcome outcome;
  for (int generation = 1;; ++generation) {
    const auto previous = archive.population(generation - 1);
    if (!previous || previous->empty() || !archive.population(generation)) break;
    // The worst member is the population's last, as the evolution takes it.
    const CandidateRecord& worst = byId.at(previous->back());
    const std::vector<EvaluationRecord> worstRuns = archive.evaluations(worst.id);
    const JudgeContext context{config, jobs, &worst, worstRuns, noEarlier};
    for (const auto& [id, candidate] : byId) {
      if (candidate.generation != generation || candidate.status != CandidateStatus::Evaluated) continue;
      const std::vector<EvaluationRecord> runs = archive.evaluations(id);
      if (static_cast<int>(runs.size()) != jobs) continue;
      CandidateRecord pending = candidate;
      pending.status = CandidateStatus::Pending;
      pending.fitness.reset();
      CandidateJudge judge(pending, context, earlyStopSeed(config.seed, generation, candidate.slot));
      for (const auto& run : runs) judge.add(run);
      ++outcome.judged;
      outcome.runs += jobs;
      outcome.runsUsed += judge.used();
      if (judge.record().status == CandidateStatus::EarlyStopped) {
        ++outcome.stopped;
        outcome.falseStops += *candidate.fitness < *worst.fitness;
      }
    }
  }
  return outcome;
}

}  // namespace ails::evolve

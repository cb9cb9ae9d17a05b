#pragma once
// The verdict on one candidate, from its runs taken in the training set's job
// order whatever order they finish in: a fault disqualifies it, the same
// search as an earlier generation's candidate makes it a duplicate, the
// paper's early stopping ends it, else its fitness is the mean gap. Runs
// made ahead of the verdict wait until the runs before them are in, so the
// verdict and the runs it used are the same on one thread, many threads or
// many ranks.
//
// Early stopping compares the runs so far with the population's worst
// member's same runs (same instances, same seeds), under one of two rules:
//  - paired-test (the default): after at least `earlyStopMinRuns` runs, stop
//    when the mean paired difference exceeds `earlyStopZ` standard errors of
//    the differences: a one-sided test that the candidate is worse on these
//    runs, so that a stop is beyond the runs' noise;
//  - paper: after the first instance's seeds, once the mean is worse, stop
//    with probability min(p + 0.1, max(p, excess)), the excess in gap points.

#include "evolve/Archive.h"
#include "evolve/EvolveConfig.h"
#include "solver/Random.h"

#include <map>
#include <string>
#include <vector>

namespace ails::evolve {

// Searches of earlier generations, by what their first instance's runs found.
using Trajectories = std::map<std::string, long long>;
// The runs on the first instance (every seed) as (cost, iteration of the best).
std::string trajectoryKey(const std::vector<const JobResult*>& runs);

struct JudgeContext {
  const EvolveConfig& config;
  int jobs;                                        // runs of a full evaluation
  const CandidateRecord* worst;                    // the population's worst member, if any
  const std::vector<EvaluationRecord>& worstRuns;  // its runs, in job order
  const Trajectories& earlier;
};

class CandidateJudge {
 public:
  CandidateJudge(CandidateRecord candidate, const JudgeContext& context, std::uint64_t earlyStopSeed);

  // Takes a run (ignored when the verdict is in or the job is already there)
  // and applies every run now in order.
  void add(const EvaluationRecord& run);
  bool settled() const { return settled_; }
  bool has(int job) const { return runs_.count(job) > 0; }
  int used() const { return used_; }  // runs the verdict rests on: jobs [0, used)
  // Runs in past the verdict's: made ahead of it and not needed.
  int unused() const { return static_cast<int>(runs_.size()) - used_; }
  double unusedCpuSeconds() const;
  const CandidateRecord& record() const { return candidate_; }

 private:
  void decide(int job);  // applies run `job`, the next in order
  // Whether the early-stop rule ends the evaluation after `done` runs; fills `why`.
  bool stopsEarly(int done, std::string& why);

  CandidateRecord candidate_;
  JudgeContext context_;
  solver::Random stopDraws_;
  std::map<int, EvaluationRecord> runs_;
  int used_ = 0;
  double sum_ = 0;
  bool settled_ = false;
};

}  // namespace ails::evolve

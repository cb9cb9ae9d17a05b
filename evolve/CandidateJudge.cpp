#include "evolve/CandidateJudge.h"

#include <algorithm>
#include <cstdio>

namespace ails::evolve {

// Two heuristics that agree on all of these made the same search, which the
// probes can miss when they differ only in states the search never reaches.
std::string trajectoryKey(const std::vector<const JobResult*>& runs) {
  std::string key;
  char part[64];
  for (const JobResult* r : runs) {
    std::snprintf(part, sizeof part, "%.6f@%lld;", r->cost, r->iterationOfBest);
    key += part;
  }
  return key;
}

CandidateJudge::CandidateJudge(CandidateRecord candidate, const JudgeContext& context, std::uint64_t earlyStopSeed)
    : candidate_(std::move(candidate)), context_(context), stopDraws_(earlyStopSeed) {}

void CandidateJudge::add(const EvaluationRecord& run) {
  if (settled_ || runs_.count(run.job)) return;
  runs_.emplace(run.job, run);
  while (!settled_ && runs_.count(used_)) decide(used_);
}

double CandidateJudge::unusedCpuSeconds() const {
  double sum = 0;
  for (auto it = runs_.lower_bound(used_); it != runs_.end(); ++it) sum += it->second.result.cpuSeconds;
  return sum;
}

void CandidateJudge::decide(int job) {
  const EvolveConfig& config = context_.config;
  const int jobs = static_cast<int>(context_.training.jobs().size());
  const int seeds = static_cast<int>(config.seeds.size());
  const EvaluationRecord& run = runs_.at(job);
  const JobResult& r = run.result;
  used_ = job + 1;
  if (r.faulted()) {
    candidate_.status = CandidateStatus::Faulty;
    candidate_.diagnostics = run.instance + " seed " + std::to_string(run.seed) + ": " +
                             (!r.error.empty() ? r.error
                                               : std::to_string(r.faults.faultedCalls) + " faulted and " +
                                                     std::to_string(r.faults.underfilled) + " short selections of " +
                                                     std::to_string(r.faults.calls) + " calls; last: " + r.lastFault);
    settled_ = true;
    return;
  }
  sum_ += r.gap;
  const int done = used_;
  if (done == seeds) {
    std::vector<const JobResult*> head;
    for (int k = 0; k < done; ++k) head.push_back(&runs_.at(k).result);
    if (auto twin = context_.earlier.find(trajectoryKey(head)); twin != context_.earlier.end()) {
      candidate_.status = CandidateStatus::Duplicate;
      candidate_.duplicateOf = twin->second;
      candidate_.diagnostics =
          "the same search on " + run.instance + " (every seed) as #" + std::to_string(twin->second);
      settled_ = true;
      return;
    }
  }
  // The paper's early stopping: once the runs so far are worse on average
  // than the worst member's same runs, the evaluation ends with probability
  // min(p + 0.1, max(p, excess)), the excess in gap points. The first check
  // comes after the first instance's seeds, so that one unlucky run does
  // not decide.
  const auto& worstRuns = context_.worstRuns;
  if (context_.worst && config.earlyStop && done < jobs && done >= seeds &&
      done <= static_cast<int>(worstRuns.size())) {
    double worstSum = 0;
    for (int k = 0; k < done; ++k) worstSum += worstRuns[k].result.gap;
    const double excess = (sum_ - worstSum) / done;
    if (excess > 0) {
      const double p = std::min(config.earlyStopFloor + 0.1, std::max(config.earlyStopFloor, excess));
      if (stopDraws_.uniform() < p) {
        candidate_.status = CandidateStatus::EarlyStopped;
        char text[200];
        std::snprintf(text, sizeof text,
                      "stopped after %d of %d runs: mean gap %.3f%%, worst member #%lld had %.3f%% on them", done, jobs,
                      sum_ / done, context_.worst->id, worstSum / done);
        candidate_.diagnostics = text;
        settled_ = true;
        return;
      }
    }
  }
  if (done == jobs) {
    candidate_.fitness = sum_ / static_cast<double>(jobs);
    candidate_.status = CandidateStatus::Evaluated;
    settled_ = true;
  }
}

}  // namespace ails::evolve

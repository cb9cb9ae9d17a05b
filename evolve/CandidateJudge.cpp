#include "evolve/CandidateJudge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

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
  const int jobs = context_.jobs;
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
  std::string why;
  if (context_.worst && config.earlyStop && done < jobs && done <= static_cast<int>(context_.worstRuns.size()) &&
      stopsEarly(done, why)) {
    candidate_.status = CandidateStatus::EarlyStopped;
    candidate_.diagnostics = why;
    settled_ = true;
    return;
  }
  if (done == jobs) {
    candidate_.fitness = sum_ / static_cast<double>(jobs);
    candidate_.status = CandidateStatus::Evaluated;
    settled_ = true;
  }
}

bool CandidateJudge::stopsEarly(int done, std::string& why) {
  const EvolveConfig& config = context_.config;
  const auto& worstRuns = context_.worstRuns;
  double worstSum = 0;
  for (int k = 0; k < done; ++k) worstSum += worstRuns[k].result.gap;
  char text[260];
  if (config.earlyStopRule == EarlyStopRule::Paper) {
    const double excess = (sum_ - worstSum) / done;
    // The first check comes after the first instance's seeds, so that one unlucky run does not decide.
    if (done < static_cast<int>(config.seeds.size()) || excess <= 0) return false;
    const double p = std::min(config.earlyStopFloor + 0.1, std::max(config.earlyStopFloor, excess));
    if (stopDraws_.uniform() >= p) return false;
    std::snprintf(text, sizeof text,
                  "stopped after %d of %d runs: mean gap %.3f%%, worst member #%lld had %.3f%% on them", done,
                  context_.jobs, sum_ / done, context_.worst->id, worstSum / done);
  } else {
    // Decided at instance boundaries, on the differences of the instances' mean gaps (runs of
    // one instance are alike, so they are one observation). The remaining instances are
    // predicted from the ones seen: their sum has mean (M - m) e and variance
    // (M - m) s^2 (1 + (M - m) / m), the estimate's own uncertainty included.
    const int seeds = static_cast<int>(config.seeds.size());
    const int instances = context_.jobs / seeds, seen = done / seeds;
    if (done % seeds != 0 || seen < 2 || done < config.earlyStopMinRuns) return false;
    std::vector<double> differences(seen, 0.0);
    for (int k = 0; k < done; ++k) differences[k / seeds] += (runs_.at(k).result.gap - worstRuns[k].result.gap) / seeds;
    double sum = 0;
    for (double e : differences) sum += e;
    const double mean = sum / seen;
    double squares = 0;
    for (double e : differences) squares += (e - mean) * (e - mean);
    const int left = instances - seen;
    const double spread = std::sqrt(squares / (seen - 1) * left * (1.0 + static_cast<double>(left) / seen));
    const double predicted = (sum + left * mean) / instances;  // final mean difference
    const double optimistic = predicted - config.earlyStopZ * spread / instances;
    if (optimistic <= 0) return false;
    std::snprintf(text, sizeof text,
                  "stopped after %d of %d runs: mean gap %.3f%%, worst member #%lld had %.3f%% on them; predicted "
                  "final mean %.3f points worse, at least %.3f (z = %.1f)",
                  done, context_.jobs, sum_ / done, context_.worst->id, worstSum / done, predicted, optimistic,
                  config.earlyStopZ);
  }
  why = text;
  return true;
}

}  // namespace ails::evolve

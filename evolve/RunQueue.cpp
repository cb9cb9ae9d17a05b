#include "evolve/RunQueue.h"

#include <algorithm>
#include <tuple>

namespace ails::evolve {

RunQueue::RunQueue(const TrainingSet& training) : training_(training), certainRuns_(0) {
  for (const Job& j : training.jobs())
    if (j.instance == 0) ++certainRuns_;
}

void RunQueue::add(CandidateJudge judge, std::uint64_t programHash, std::shared_ptr<const CandidateSource> source) {
  Entry e{std::move(judge), programHash, std::move(source), std::vector<char>(training_.jobs().size(), 0), 0};
  for (std::size_t j = 0; j < e.handedOut.size(); ++j) e.handedOut[j] = e.judge.has(static_cast<int>(j));
  entries_.push_back(std::move(e));
}

int RunQueue::firstNotHandedOut(Entry& e) const {
  while (e.firstNotHandedOut < static_cast<int>(e.handedOut.size()) && e.handedOut[e.firstNotHandedOut])
    ++e.firstNotHandedOut;
  return e.firstNotHandedOut;
}

std::optional<EvaluationTask> RunQueue::next() {
  Entry* best = nullptr;
  std::tuple<int, int> bestKey{};
  for (Entry& e : entries_) {
    if (e.judge.settled()) continue;
    const int job = firstNotHandedOut(e);
    if (job >= static_cast<int>(e.handedOut.size())) continue;
    // How many verdicts stand between the runs in and this one: none up to
    // the next run in order, nor within the first instance's seeds.
    const int ahead = std::max(0, job - std::max(certainRuns_ - 1, e.judge.used()));
    const int size = training_.instance(training_.jobs()[job].instance).numCustomers();
    const std::tuple<int, int> key{ahead, -size};
    if (!best || key < bestKey) {
      best = &e;
      bestKey = key;
    }
  }
  if (!best) return std::nullopt;
  const int job = best->firstNotHandedOut;
  best->handedOut[job] = 1;
  return EvaluationTask{best->judge.record().id, job, best->programHash, best->source};
}

void RunQueue::handBack(const EvaluationTask& task) {
  for (Entry& e : entries_)
    if (e.judge.record().id == task.candidate && !e.judge.has(task.job)) {
      e.handedOut[task.job] = 0;
      e.firstNotHandedOut = std::min(e.firstNotHandedOut, task.job);
    }
}

CandidateJudge* RunQueue::judge(long long candidate) {
  for (Entry& e : entries_)
    if (e.judge.record().id == candidate) return &e.judge;
  return nullptr;
}

}  // namespace ails::evolve

#pragma once
// Evaluation runs on threads of this process: the single-machine runner, and
// the engine inside each MPI evaluator rank.

#include "evolve/JobRunner.h"
#include "evolve/ProgramCache.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace ails::evolve {

class LocalRunner final : public JobRunner {
 public:
  LocalRunner(const TrainingSet& training, const EvaluationBudget& budget, loader::Backend backend, int threads);
  ~LocalRunner() override;  // finishes the runs under way

  RunnerStep step(const TaskSource& next, std::chrono::milliseconds wait) override;
  int slots() const override { return static_cast<int>(threads_.size()); }
  int inFlight() const override;

 private:
  void work();

  const TrainingSet& training_;
  EvaluationBudget budget_;
  loader::Backend backend_;
  ProgramCache cache_;
  mutable std::mutex mutex_;
  std::condition_variable taskReady_;
  std::condition_variable resultReady_;
  std::deque<EvaluationTask> tasks_;
  std::vector<TaskResult> results_;
  int inFlight_ = 0;
  bool closing_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace ails::evolve

#include "evolve/LocalRunner.h"

#include <algorithm>

namespace ails::evolve {

LocalRunner::LocalRunner(const TrainingSet& training, const EvaluationBudget& budget, loader::Backend backend,
                         int threads)
    : training_(training), budget_(budget), backend_(backend), cache_(backend) {
  for (int t = 0; t < std::max(1, threads); ++t) threads_.emplace_back([this] { work(); });
}

LocalRunner::~LocalRunner() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    tasks_.clear();
  }
  taskReady_.notify_all();
  for (auto& t : threads_) t.join();
}

int LocalRunner::inFlight() const {
  std::lock_guard lock(mutex_);
  return inFlight_;
}

RunnerStep LocalRunner::step(const TaskSource& next, std::chrono::milliseconds wait) {
  std::unique_lock lock(mutex_);
  int added = 0;
  while (inFlight_ < slots()) {
    std::optional<EvaluationTask> task = next();
    if (!task) break;
    tasks_.push_back(std::move(*task));
    ++inFlight_;
    ++added;
  }
  if (added > 0) taskReady_.notify_all();
  if (inFlight_ > 0) resultReady_.wait_for(lock, wait, [this] { return !results_.empty(); });
  RunnerStep out;
  out.finished.swap(results_);
  inFlight_ -= static_cast<int>(out.finished.size());
  return out;
}

void LocalRunner::work() {
  for (;;) {
    EvaluationTask task;
    {
      std::unique_lock lock(mutex_);
      taskReady_.wait(lock, [this] { return closing_ || !tasks_.empty(); });
      if (closing_) return;
      task = std::move(tasks_.front());
      tasks_.pop_front();
    }
    TaskResult done{task.candidate, task.job, {}};
    try {
      const auto program = cache_.program(task.programHash, task.source.get());
      done.result = training_.run(program, training_.jobs().at(static_cast<std::size_t>(task.job)), budget_, backend_);
    } catch (const std::exception& e) {
      done.result.error = e.what();
    }
    {
      std::lock_guard lock(mutex_);
      results_.push_back(std::move(done));
    }
    resultReady_.notify_all();
  }
}

}  // namespace ails::evolve

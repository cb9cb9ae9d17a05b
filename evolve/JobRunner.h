#pragma once
// Where evaluation runs happen: threads of this process (LocalRunner) or
// evaluator ranks under MPI (mpi::Coordinator). The evolution loop decides which
// run comes next; a runner only keeps its slots busy and hands results back.

#include "evolve/Evaluator.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ails::evolve {

// A candidate's text and the file name its faults are reported under.
struct CandidateSource {
  std::string fileName;
  std::string text;
};

// One run of a candidate: job `job` of the training set. A candidate travels
// as its source and the hash of its canonical form, by which ranks cache it.
struct EvaluationTask {
  long long candidate = 0;
  int job = 0;
  std::uint64_t programHash = 0;
  std::shared_ptr<const CandidateSource> source;
};

struct TaskResult {
  long long candidate = 0;
  int job = 0;
  JobResult result;
};

struct RunnerStep {
  std::vector<TaskResult> finished;
  std::vector<EvaluationTask> lost;  // handed to a rank that died or stopped answering: to be handed out again
};

class JobRunner {
 public:
  using TaskSource = std::function<std::optional<EvaluationTask>()>;
  virtual ~JobRunner() = default;
  // Fills every free slot with tasks from `next` (nullopt: none for now),
  // then returns what finished, waiting up to `wait` for something to.
  virtual RunnerStep step(const TaskSource& next, std::chrono::milliseconds wait) = 0;
  virtual int slots() const = 0;     // runs it can make at once
  virtual int inFlight() const = 0;  // runs handed out and not yet returned
};

}  // namespace ails::evolve

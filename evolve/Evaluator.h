#pragma once
// Fitness of a candidate: AILS with the candidate as its only ruin heuristic,
// run on the training instances x seeds with an iteration budget (so that
// fitness does not depend on machine load) or a time budget; the fitness is
// the mean gap to the best-known costs, in percent. Every solution is checked
// by the independent checker.

#include "dsl/Frontend.h"
#include "loader/Backend.h"
#include "solver/AilsParams.h"
#include "solver/Instance.h"
#include "solver/NeighbourLists.h"
#include "solver/RuinHost.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ails::evolve {

struct TrainingInstance {
  std::string name;
  std::string path;
  double bestKnown = 0;
};

struct EvaluationBudget {
  long long iterations = 0;          // per run; 0 when seconds or iterationsPerCustomer is used
  double seconds = 0;                // per run
  std::int64_t fuel = 0;             // back edges per ruin call
  double iterationsPerCustomer = 0;  // per run: this x n iterations, n the instance's customers
};

// One run of a candidate: the index into TrainingSet::jobs().
struct JobResult {
  double cost = 0;
  double gap = 0;  // %
  long long iterations = 0;
  long long iterationOfBest = 0;
  double seconds = 0;
  double cpuSeconds = 0;
  solver::RuinStats faults;
  std::string lastFault;
  std::string error;  // a failed run (infeasible or rejected solution)

  bool faulted() const {
    return faults.faultedCalls > 0 || faults.underfilled > 0 || faults.invalidIds > 0 || !error.empty();
  }
};

struct Job {
  int instance = 0;
  std::uint64_t seed = 0;
};

// CPU time of the calling thread.
double threadCpuSeconds();

class TrainingSet {
 public:
  // Reads every instance once; the instances and their neighbour lists are
  // shared read-only by all evaluations.
  TrainingSet(std::vector<TrainingInstance> instances, std::vector<std::uint64_t> seeds);

  const std::vector<Job>& jobs() const { return jobs_; }
  const TrainingInstance& describe(int instance) const { return instances_[instance]; }
  const solver::Instance& instance(int index) const { return *loaded_[index].instance; }

  JobResult run(const std::shared_ptr<const dsl::CheckedProgram>& program, const Job& job,
                const EvaluationBudget& budget, loader::Backend backend) const;

 private:
  struct Loaded {
    std::unique_ptr<solver::Instance> instance;
    std::unique_ptr<solver::NeighbourLists> neighbours;
  };
  std::vector<TrainingInstance> instances_;
  std::vector<Loaded> loaded_;
  std::vector<Job> jobs_;
  solver::AilsParams params_;
};

}  // namespace ails::evolve

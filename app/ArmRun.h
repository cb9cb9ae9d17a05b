#pragma once
// One arm on one (instance, seed): the child process to start, and the record
// made from what it left behind, its solution checked independently.

#include "app/ArmSpec.h"
#include "app/BenchPlan.h"
#include "app/ChildProcess.h"
#include "app/RunRecord.h"

#include <string>

namespace ails::app {

struct ArmTask {
  const ArmSpec* arm = nullptr;
  const PlannedInstance* instance = nullptr;
  unsigned seed = 1;
  double budget = 0;  // the same for every arm
  BudgetUnit unit = BudgetUnit::Seconds;
  double timeout = 0;   // seconds after which the run is killed
  std::string ails;     // the `ails` executable that runs the solve arms
  std::string workDir;  // where the child's output files go
  int cpu = -1;
};

// The default timeout of a run: under a time budget, the budget plus a generous grace for start-up,
// instance reading and a slow machine; under an iteration budget, whose time no one knows before,
// an hour (a .rh heuristic's fuel bounds each iteration, so only a far too large budget gets there).
double defaultTimeout(double budget, BudgetUnit unit);
// The timed run.
ChildCommand armCommand(const ArmTask& task);
// A short untimed run before the benchmark (one iteration; for AILS-II about a
// second, which also compiles its classes once): it catches a bad arm early.
ChildCommand armTrialCommand(const ArmTask& task);
RunRecord armRecord(const ArmTask& task, const ChildOutcome& outcome);

}  // namespace ails::app

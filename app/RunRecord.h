#pragma once
// One run of a side-by-side comparison (`ails bench --arm`): one arm on one
// instance with one seed, as the table, the statistics and the CSV see it.

#include "app/RunBudget.h"

#include <optional>
#include <string>

namespace ails::app {

enum class RunStatus {
  Ok,          // a solution: checked by solver::checkSolution, or (checked = false) the solver's own claim
  Infeasible,  // the checker rejected the solution
  Failed,      // the child exited with an error, or its output could not be read
  TimedOut,    // killed after the budget and the grace time
  NoSolution,  // it ran but reported no solution within the budget
};

const char* statusName(RunStatus status);
std::optional<RunStatus> parseStatus(const std::string& name);

struct RunRecord {
  std::string arm;
  std::string instance;  // the name, X-n101-k25, never a path
  unsigned seed = 1;
  double budget = 0;  // in budgetUnit
  BudgetUnit budgetUnit = BudgetUnit::Seconds;
  std::optional<double> cost, gap;  // gap in % of the BKS, when the instance has one
  bool feasible = false, checked = false;
  double seconds = 0;  // wall time of the child process
  std::optional<long long> iterations;
  std::optional<double> searchSeconds;  // the solver's own search time, for iterations per second
  RunStatus status = RunStatus::Failed;
  std::string note;  // why it failed, or how its cost was obtained
  bool ok() const { return status == RunStatus::Ok; }
};

}  // namespace ails::app

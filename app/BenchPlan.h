#pragma once
// What a benchmark runs: the instances of a protocol (or of --instance), their
// budgets (factor x n seconds, or iterations: a fixed number or so many per
// customer) and best-known costs, and the seeds.

#include "app/RunBudget.h"

#include <optional>
#include <string>
#include <vector>

namespace ails::app {

struct PlannedInstance {
  std::string name;  // the file's stem, X-n101-k25: what tables and CSV files show
  std::string path;
  int n = 0;          // protocolSize
  int customers = 0;  // DIMENSION - 1
  std::optional<double> bks;
};

struct BenchPlan {
  std::string label;  // the protocol's name, or "custom" for --instance lists
  std::string instancesDir;
  double factor = 0.1;
  std::vector<unsigned> seeds;
  std::vector<PlannedInstance> instances;
  std::optional<long long> iterations;          // a fixed iteration budget per run, instead of time
  std::optional<double> iterationsPerCustomer;  // or this x customers iterations (at least 1)

  BudgetUnit unit() const { return iterations || iterationsPerCustomer ? BudgetUnit::Iterations : BudgetUnit::Seconds; }
  // In unit().
  double budget(const PlannedInstance& instance) const;
  // factor x n: the time budget, and under an iteration budget the estimate that orders runs.
  double budgetSeconds(const PlannedInstance& instance) const { return factor * instance.n; }
  // "0.1 x n s", "1000 iterations", "10 x n iterations (n customers)", for titles.
  std::string describeBudget() const;
};

struct BenchSelection {
  std::string protocol;
  std::vector<std::string> instances;  // overrides the protocol's list
  std::string instancesDir;            // empty: defaultInstancesDir()
  std::optional<double> factor;        // default: the protocol's
  std::vector<unsigned> seeds;         // default: 1..the protocol's seed count
  std::optional<long long> iterations;
  std::optional<double> iterationsPerCustomer;
};

// Finds every instance and its BKS; throws InputError for an unknown protocol or instance.
BenchPlan planBench(const BenchSelection& selection);

}  // namespace ails::app

#pragma once
// What a benchmark runs: the instances of a protocol (or of --instance), their
// time budgets (factor x n seconds) and best-known costs, and the seeds.

#include <optional>
#include <string>
#include <vector>

namespace ails::app {

struct PlannedInstance {
  std::string name;  // the file's stem, X-n101-k25: what tables and CSV files show
  std::string path;
  int n = 0;  // protocolSize
  std::optional<double> bks;
};

struct BenchPlan {
  std::string label;  // the protocol's name, or "custom" for --instance lists
  std::string instancesDir;
  double factor = 0.1;
  std::vector<unsigned> seeds;
  std::vector<PlannedInstance> instances;
  double budgetSeconds(const PlannedInstance& instance) const { return factor * instance.n; }
};

struct BenchSelection {
  std::string protocol;
  std::vector<std::string> instances;  // overrides the protocol's list
  std::string instancesDir;            // empty: defaultInstancesDir()
  std::optional<double> factor;        // default: the protocol's
  std::vector<unsigned> seeds;         // default: 1..the protocol's seed count
};

// Finds every instance and its BKS; throws InputError for an unknown protocol or instance.
BenchPlan planBench(const BenchSelection& selection);

}  // namespace ails::app

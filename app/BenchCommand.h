#pragma once
// `ails bench`: runs a benchmark protocol (docs/BENCHMARK.md), one run per
// job in parallel, and prints a markdown table of checked results; with --arm,
// compares solvers or configurations side by side (app/ArmBench.h).

#include "app/ArmBench.h"
#include "app/SearchOptions.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace ails::app {

struct BenchArgs {
  std::string protocol = "Q3";
  std::vector<std::string> instances;  // overrides the protocol's list
  std::string instancesDir;
  std::optional<double> factor;
  std::optional<long long> iterations;
  std::optional<double> iterationsPerCustomer;
  std::vector<unsigned> seeds;
  int jobs = 0;
  std::string csv, markdown, svgDir;
  bool list = false;
  SearchOptions search;
  ArmBenchOptions side;  // --arm, --resume, --from-csv, --tie-tolerance, --run-timeout (csv and markdown are copied in)
};

CLI::App* addBenchCommand(CLI::App& app, BenchArgs& args);
int runBench(const BenchArgs& args);

}  // namespace ails::app

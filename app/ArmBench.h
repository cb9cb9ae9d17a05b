#pragma once
// `ails bench --arm NAME=SPEC ...`: a side-by-side comparison. Every (instance,
// seed) is run by all arms at the same time, each pinned to its own core, with
// the same budget (time, or iterations for the arms that take them); every
// solution is checked; the report compares each arm with the first
// (docs/BENCHMARK.md, "Side by side").

#include "app/BenchPlan.h"

#include <optional>
#include <string>
#include <vector>

namespace ails::app {

struct ArmBenchOptions {
  std::vector<std::string> arms;     // NAME=SPEC, the first the reference
  std::string csv;                   // one line per run, rewritten after every (instance, seed)
  std::string resume;                // a CSV of an earlier run: its runs are not run again
  std::string fromCsv;               // only print the report of this CSV
  std::string markdown;              // also write the report here
  double tieTolerance = 0;           // percentage points of gap
  std::optional<double> runTimeout;  // seconds; default: defaultTimeout (app/ArmRun.h)
};

// Both return 0 when every run gave a solution, 1 otherwise; they throw InputError for bad arguments.
int runArmBench(const BenchSelection& selection, const ArmBenchOptions& options);
int printArmReport(const ArmBenchOptions& options);

}  // namespace ails::app

#pragma once
// What `ails bench` reports: the markdown table, the CSV and the convergence curves.

#include "app/ProgressLine.h"

#include <optional>
#include <string>
#include <vector>

namespace ails::app {

struct BenchRun {
  std::string name, path;
  unsigned seed = 1;
  int n = 0;
  double budgetSeconds = 0;                  // the time budget; under an iteration budget, an estimate for ordering
  std::optional<long long> iterationBudget;  // instead of time
  std::optional<double> bks;
  // Results
  bool done = false, feasible = false;
  std::string error;
  double cost = 0, seconds = 0, secondsToBest = 0;
  long long iterations = 0;
  std::vector<TracePoint> trace;
};

std::string benchTable(const std::vector<BenchRun>& runs, const std::string& title);
void writeBenchCsv(const std::string& path, const std::vector<BenchRun>& runs);
// One SVG per instance: gap (or cost) against time, a curve per seed.
void drawBenchCurves(const std::string& dir, const std::vector<BenchRun>& runs);

}  // namespace ails::app

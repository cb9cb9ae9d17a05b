#pragma once
// `ails solve INSTANCE`: one AILS run, checked, written, summarised.

#include "app/SearchOptions.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace ails::app {

struct SolveArgs {
  std::string instance;
  SearchOptions search;
  std::optional<double> seconds;
  std::optional<long long> iterations;
  std::optional<double> target;
  std::uint64_t seed = 1;
  std::optional<double> bestKnown;
  std::string out, trace, svg;
  bool json = false, quiet = false;
};

CLI::App* addSolveCommand(CLI::App& app, SolveArgs& args);
int runSolve(const SolveArgs& args);

// The default time limit when no stopping flag is given: n/10 seconds, at least 5.
double defaultSeconds(int numNodes);

}  // namespace ails::app

#pragma once
// The options `solve` and `bench` share: AILS parameters, ruin heuristics,
// distance rounding.

#include "dsl/DslRuin.h"
#include "solver/AilsParams.h"
#include "solver/CvrplibReader.h"
#include "solver/RuinHeuristic.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

namespace ails::app {

struct SearchOptions {
  solver::AilsParams params;
  std::vector<std::string> ruins{"concentric", "sequential"};
  std::string backend = "auto";
  long long fuel = dsl::kDefaultFuel;
  bool noRound = false;
  std::vector<std::string> rules;  // --rule NAME=VALUE, applied to params as parsed
  solver::ReadOptions readOptions() const { return {!noRound}; }
};

void addSearchOptions(CLI::App& command, SearchOptions& options);

// One heuristic per --ruin value (a built-in name or a .rh file with optional
// settings); throws InputError for an unknown name or a bad file.
std::vector<std::unique_ptr<solver::RuinHeuristic>> makeRuins(const SearchOptions& options);
std::vector<solver::RuinHeuristic*> borrow(const std::vector<std::unique_ptr<solver::RuinHeuristic>>& owned);

}  // namespace ails::app

#pragma once
// The JSON documents of `ails solve --json` and `ails check-solution --json`
// (docs/json-schema.md): a summary, then one object per route, as VROOM shapes its output.

#include "solver/Ails.h"
#include "solver/Instance.h"
#include "solver/Solution.h"
#include "solver/SolutionChecker.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ails::app {

inline constexpr const char* kSolutionSchema = "ails-solution/1";
inline constexpr const char* kCheckSchema = "ails-check/1";

// One object per non-empty route, numbered as the .sol's "Route #k": vehicle, customers (as in the
// .sol), load, cost and distance (equal: the CVRP objective is the distance).
nlohmann::json routesJson(const solver::Instance& instance, const solver::Solution& solution);

struct SolveFacts {
  const solver::Instance& instance;
  const solver::SearchResult& result;
  const solver::CheckReport& check;  // of result.best, feasible
  std::uint64_t seed = 0;
  std::optional<double> bestKnown;
};
nlohmann::json solutionDocument(const SolveFacts& facts);

struct CheckFacts {
  const solver::Instance& instance;
  const std::string& solutionPath;
  const solver::CheckReport& check;
  std::optional<double> statedCost;
  const std::vector<std::string>& ignoredKeys;
};
nlohmann::json checkDocument(const CheckFacts& facts);

}  // namespace ails::app

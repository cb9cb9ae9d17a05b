#pragma once
// The independent checker: it recomputes everything from the instance and the
// routes alone, sharing no bookkeeping with the search.

#include "solver/Instance.h"
#include "solver/Solution.h"

#include <optional>
#include <string>
#include <vector>

namespace ails::solver {

struct CheckReport {
  bool feasible = false;
  double cost = 0;
  int routes = 0;  // non-empty routes
  std::vector<std::string> violations;
};

// `claimedCost`, when given, must match the recomputed cost (to 1e-6 relative).
CheckReport checkSolution(const Instance& instance, const Solution& solution,
                          std::optional<double> claimedCost = std::nullopt);

}  // namespace ails::solver

#pragma once
// A solution as plain routes of customer indices (1..n), the form that is
// written, read and checked; the search works on WorkingSolution.

#include <vector>

namespace ails::solver {

struct Solution {
  std::vector<std::vector<int>> routes;
};

}  // namespace ails::solver

#include "solver/RuinHost.h"

#include <algorithm>

namespace ails::solver {

SolutionView makeSolutionView(const WorkingSolution& solution, const NeighbourLists& neighbours) {
  return {&solution.instance(),      &neighbours,
          solution.predArray(),      solution.succArray(),
          solution.routeOfArray(),   solution.routeLoadArray(),
          solution.routeSizeArray(), solution.routeFirstArray(),
          solution.numRoutes(),      solution.instance().numCustomers()};
}

RuinHost::RuinHost(const NeighbourLists& neighbours) : neighbours_(&neighbours) {}

const std::vector<int>& RuinHost::select(RuinHeuristic& heuristic, const WorkingSolution& solution, int omega,
                                         Random& random, RuinStats& stats) {
  const int n = solution.instance().numCustomers();
  omega = std::clamp(omega, 1, n);
  const SolutionView view = makeSolutionView(solution, *neighbours_);
  raw_.clear();
  if (heuristic.select(view, omega, random, raw_) != 0) ++stats.faultedCalls;
  ++stats.calls;

  chosen_.assign(n + 1, 0);
  selection_.clear();
  for (int c : raw_) {
    if (static_cast<int>(selection_.size()) == omega) break;
    if (c < 1 || c > n || chosen_[c]) {
      ++stats.invalidIds;
      continue;
    }
    chosen_[c] = 1;
    selection_.push_back(c);
  }
  if (static_cast<int>(selection_.size()) < omega) {
    ++stats.underfilled;
    while (static_cast<int>(selection_.size()) < omega) {
      int c = 1 + random.below(n);
      while (chosen_[c]) c = c % n + 1;
      chosen_[c] = 1;
      selection_.push_back(c);
      ++stats.fallbackCustomers;
    }
  }
  return selection_;
}

}  // namespace ails::solver

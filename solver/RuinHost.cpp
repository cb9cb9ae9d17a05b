#include "solver/RuinHost.h"

#include <algorithm>

namespace ails::solver {

SolutionView makeSolutionView(const WorkingSolution& solution, const NeighbourLists& neighbours) {
  return {&solution.instance(),      &neighbours,
          solution.predArray(),      solution.succArray(),
          solution.routeOfArray(),   solution.routeLoadArray(),
          solution.routeSizeArray(), solution.routeFirstArray(),
          solution.numRoutes(),      solution.instance().numCustomers(),
          solution.positionArray()};
}

RuinHost::RuinHost(const NeighbourLists& neighbours) : neighbours_(&neighbours) {}

const std::vector<int>& RuinHost::select(RuinHeuristic& heuristic, const WorkingSolution& solution, int omega,
                                         Random& random, RuinStats& stats) {
  const int n = solution.instance().numCustomers();
  omega = std::clamp(omega, 1, n);
  const SolutionView view = makeSolutionView(solution, *neighbours_);
  raw_.clear();
  raw_.reserve(n);
  if (heuristic.select(view, omega, random, raw_) != 0) ++stats.faultedCalls;
  ++stats.calls;

  // Marks of this call only, so that no call costs O(n).
  if (static_cast<int>(chosen_.size()) != n + 1) chosen_.assign(n + 1, 0);
  ++call_;
  auto chosen = [&](int c) { return chosen_[c] == call_; };
  selection_.clear();
  for (int c : raw_) {
    if (static_cast<int>(selection_.size()) == omega) break;
    if (c < 1 || c > n || chosen(c)) {
      ++stats.invalidIds;
      continue;
    }
    chosen_[c] = call_;
    selection_.push_back(c);
  }
  if (static_cast<int>(selection_.size()) < omega) {
    ++stats.underfilled;
    while (static_cast<int>(selection_.size()) < omega) {
      int c = 1 + random.below(n);
      while (chosen(c)) c = c % n + 1;
      chosen_[c] = call_;
      selection_.push_back(c);
      ++stats.fallbackCustomers;
    }
  }
  return selection_;
}

}  // namespace ails::solver

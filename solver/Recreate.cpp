#include "solver/Recreate.h"

#include <limits>

namespace ails::solver {

void shuffle(std::vector<int>& items, Random& random) {
  for (int i = static_cast<int>(items.size()) - 1; i > 0; --i) std::swap(items[i], items[random.below(i + 1)]);
}

Recreate::Recreate(const NeighbourLists& neighbours, int varphi) : neighbours_(&neighbours), varphi_(varphi) {}

void Recreate::insertAll(WorkingSolution& solution, std::vector<int>& customers, InsertionRule rule,
                         Random& random) {
  shuffle(customers, random);
  const int limit = rule == InsertionRule::Distance ? 1 : varphi_;
  for (int u : customers) insertOne(solution, u, limit);
}

void Recreate::insertOne(WorkingSolution& s, int u, int limit) {
  const Instance& inst = s.instance();
  double bestCost = std::numeric_limits<double>::infinity();
  int bestRoute = -1, bestPosition = 0;
  auto consider = [&](int v) {
    // After v, or before v (after its predecessor, possibly the depot).
    const int next = s.succ(v), prev = s.pred(v);
    const double after = inst.dist(v, u) + inst.dist(u, next) - inst.dist(v, next);
    const double before = inst.dist(prev, u) + inst.dist(u, v) - inst.dist(prev, v);
    if (after < bestCost) bestCost = after, bestRoute = s.routeOf(v), bestPosition = s.position(v) + 1;
    if (before < bestCost) bestCost = before, bestRoute = s.routeOf(v), bestPosition = s.position(v);
  };
  const int* ring = neighbours_->of(u);
  int found = 0;
  for (int i = 0; i < neighbours_->k() && found < limit; ++i) {
    if (!s.contains(ring[i])) continue;
    consider(ring[i]);
    ++found;
  }
  if (found == 0) {
    for (int r = 0; r < s.numRoutes(); ++r)
      for (int v : s.route(r)) consider(v);
  }
  if (bestRoute < 0) {  // nothing is routed: open a route
    bestRoute = s.addEmptyRoute();
    bestPosition = 0;
  }
  s.insertAt(u, bestRoute, bestPosition);
}

}  // namespace ails::solver

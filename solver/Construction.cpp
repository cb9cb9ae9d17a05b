#include "solver/Construction.h"

#include "solver/Recreate.h"

#include <algorithm>
#include <numeric>

namespace ails::solver {
namespace {

// Room: nearest routed neighbours first; every route with room only when none
// of theirs has any; a new route when no route has room.
InsertionChoice cheapestWithRoom(const WorkingSolution& s, const NeighbourLists& neighbours, int u) {
  const int capacity = s.instance().capacity();
  const int q = s.instance().demand(u);
  InsertionChoice best;
  const int* ring = neighbours.of(u);
  for (int k = 0; k < neighbours.k(); ++k)
    if (s.contains(ring[k]) && s.routeLoad(s.routeOf(ring[k])) + q <= capacity)
      offerInsertionsAround(s, u, ring[k], best);
  if (best.route < 0)
    for (int r = 0; r < s.numRoutes(); ++r)
      if (s.routeLoad(r) + q <= capacity)
        for (int v : s.route(r)) offerInsertionsAround(s, u, v, best);
  return best;
}

// Ails2: every position of every route, O(routed customers) per insertion as in AILS-II.
InsertionChoice cheapestAnywhere(const WorkingSolution& s, int u) {
  InsertionChoice best;
  for (int r = 0; r < s.numRoutes(); ++r)
    for (int v : s.route(r)) offerInsertionsAround(s, u, v, best);
  return best;
}

}  // namespace

void buildGreedySolution(WorkingSolution& s, const NeighbourLists& neighbours, Random& random, ConstructionRule rule) {
  const Instance& inst = s.instance();
  const int n = inst.numCustomers();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 1);
  shuffle(order, random);
  s.assign(Solution{});
  const int seeds = std::min(n, inst.minRoutes());
  for (int i = 0; i < seeds; ++i) s.insertAt(order[i], s.addEmptyRoute(), 0);

  for (int i = seeds; i < n; ++i) {
    const int u = order[i];
    InsertionChoice best = rule == ConstructionRule::Room ? cheapestWithRoom(s, neighbours, u) : cheapestAnywhere(s, u);
    if (best.route < 0) best = {0, s.addEmptyRoute(), 0};
    s.insertAt(u, best.route, best.position);
  }
  s.markAllTouched();
}

}  // namespace ails::solver

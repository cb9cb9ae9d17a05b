#include "solver/Construction.h"

#include "solver/Recreate.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace ails::solver {

void buildGreedySolution(WorkingSolution& s, const NeighbourLists& neighbours, Random& random) {
  const Instance& inst = s.instance();
  const int n = inst.numCustomers();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 1);
  shuffle(order, random);
  s.assign(Solution{});
  const int seeds = std::min(n, inst.minRoutes());
  for (int i = 0; i < seeds; ++i) s.insertAt(order[i], s.addEmptyRoute(), 0);

  const int capacity = inst.capacity();
  for (int i = seeds; i < n; ++i) {
    const int u = order[i];
    const int q = inst.demand(u);
    double bestCost = std::numeric_limits<double>::infinity();
    int bestRoute = -1, bestPosition = 0;
    auto consider = [&](int v) {
      if (s.routeLoad(s.routeOf(v)) + q > capacity) return;
      const int next = s.succ(v), prev = s.pred(v);
      const double after = inst.dist(v, u) + inst.dist(u, next) - inst.dist(v, next);
      const double before = inst.dist(prev, u) + inst.dist(u, v) - inst.dist(prev, v);
      if (after < bestCost) bestCost = after, bestRoute = s.routeOf(v), bestPosition = s.position(v) + 1;
      if (before < bestCost) bestCost = before, bestRoute = s.routeOf(v), bestPosition = s.position(v);
    };
    // Nearest routed neighbours first; a full scan only when none has room.
    const int* ring = neighbours.of(u);
    for (int k = 0; k < neighbours.k(); ++k)
      if (s.contains(ring[k])) consider(ring[k]);
    if (bestRoute < 0)
      for (int r = 0; r < s.numRoutes(); ++r)
        for (int v : s.route(r)) consider(v);
    if (bestRoute < 0) bestRoute = s.addEmptyRoute(), bestPosition = 0;
    s.insertAt(u, bestRoute, bestPosition);
  }
  s.markAllTouched();
}

}  // namespace ails::solver

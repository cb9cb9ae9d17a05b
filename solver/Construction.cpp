#include "solver/Construction.h"

#include "solver/Recreate.h"

#include <algorithm>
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
    InsertionChoice best;
    auto consider = [&](int v) {
      if (s.routeLoad(s.routeOf(v)) + q <= capacity) offerInsertionsAround(s, u, v, best);
    };
    // Nearest routed neighbours first; a full scan only when none has room.
    const int* ring = neighbours.of(u);
    for (int k = 0; k < neighbours.k(); ++k)
      if (s.contains(ring[k])) consider(ring[k]);
    if (best.route < 0)
      for (int r = 0; r < s.numRoutes(); ++r)
        for (int v : s.route(r)) consider(v);
    if (best.route < 0) best = {0, s.addEmptyRoute(), 0};
    s.insertAt(u, best.route, best.position);
  }
  s.markAllTouched();
}

}  // namespace ails::solver

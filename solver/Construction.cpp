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
    // Nearest routed neighbours first; every route with room only when none of theirs has any.
    const int* ring = neighbours.of(u);
    for (int k = 0; k < neighbours.k(); ++k)
      if (s.contains(ring[k]) && s.routeLoad(s.routeOf(ring[k])) + q <= capacity)
        offerInsertionsAround(s, u, ring[k], best);
    if (best.route < 0)
      for (int r = 0; r < s.numRoutes(); ++r)
        if (s.routeLoad(r) + q <= capacity)
          for (int v : s.route(r)) offerInsertionsAround(s, u, v, best);
    if (best.route < 0) best = {0, s.addEmptyRoute(), 0};
    s.insertAt(u, best.route, best.position);
  }
  s.markAllTouched();
}

}  // namespace ails::solver

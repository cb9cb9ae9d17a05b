#include "solver/search/Swap.h"

#include <algorithm>

namespace ails::solver {

void applySwap(MoveContext& c, int u, int v) {
  WorkingSolution& s = c.solution();
  const int ru = s.routeOf(u), rv = s.routeOf(v);
  const int pu = s.position(u), pv = s.position(v);
  s.mutableRoute(ru)[pu] = v;
  s.mutableRoute(rv)[pv] = u;
  if (rv == ru) {
    s.refreshRoute(ru, std::min(pu, pv));
  } else {
    s.refreshRoute(ru, pu);
    s.refreshRoute(rv, pv);
  }
}

}  // namespace ails::solver

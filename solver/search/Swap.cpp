#include "solver/search/Swap.h"

namespace ails::solver {

void applySwap(MoveContext& c, int u, int v) {
  WorkingSolution& s = c.solution();
  const int ru = s.routeOf(u), rv = s.routeOf(v);
  const int pu = s.position(u), pv = s.position(v);
  s.mutableRoute(ru)[pu] = v;
  s.mutableRoute(rv)[pv] = u;
  s.refreshRoute(ru);
  if (rv != ru) s.refreshRoute(rv);
}

}  // namespace ails::solver

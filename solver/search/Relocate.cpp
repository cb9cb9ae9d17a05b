#include "solver/search/Relocate.h"

namespace ails::solver {

double relocateCost(const MoveContext& c, const Endpoint& U, const Gap& g) {
  const int u = U.node;
  if (g.after == u || g.before == u || (U.route == g.route && g.after == U.pred)) return kNoMove;
  const double distance = U.bypass - U.toPred - U.toSucc + c.d(g.after, u) + c.d(u, g.before) - g.length;
  if (U.route == g.route) return distance;
  // The penalties can fall by at most what the two routes pay now (HGS-CVRP's pruning).
  const int lu = c.solution().routeLoad(U.route), lv = c.solution().routeLoad(g.route);
  if (distance >= c.penalty(lu) + c.penalty(lv)) return kNoMove;
  const int q = c.demand(u);
  return distance + c.penaltyChange(lu, lu - q, lv, lv + q);
}

void applyRelocate(MoveContext& c, int u, int after, int route) {
  WorkingSolution& s = c.solution();
  s.remove(u);
  s.insertAfter(u, route, after);
}

}  // namespace ails::solver

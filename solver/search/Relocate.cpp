#include "solver/search/Relocate.h"

namespace ails::solver {

namespace {
double relocateDistance(const MoveContext& c, const Endpoint& U, const Gap& g) {
  const int u = U.node;
  return U.bypass - U.toPred - U.toSucc + c.d(g.after, u) + c.d(u, g.before) - g.length;
}
}  // namespace

InterRouteChange relocateChange(const MoveContext& c, const Endpoint& U, const Gap& g) {
  const int lu = c.solution().routeLoad(U.route), lv = c.solution().routeLoad(g.route);
  const int q = c.demand(U.node);
  return {relocateDistance(c, U, g), lu, lu - q, lv, lv + q};
}

double relocateCost(const MoveContext& c, const Endpoint& U, const Gap& g) {
  const int u = U.node;
  if (g.after == u || g.before == u || (U.route == g.route && g.after == U.pred)) return kNoMove;
  if (U.route == g.route) return relocateDistance(c, U, g);
  return c.price(relocateChange(c, U, g));
}

void applyRelocate(MoveContext& c, int u, int after, int route) {
  WorkingSolution& s = c.solution();
  s.remove(u);
  s.insertAfter(u, route, after);
}

}  // namespace ails::solver

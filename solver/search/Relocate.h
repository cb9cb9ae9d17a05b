#pragma once
// Relocate: a customer leaves its place for an edge of the same or another route.
// The evaluations are inline: the local search and the feasibility phase call
// them for every neighbour pair.

#include "solver/search/MoveContext.h"

namespace ails::solver {

// Moving u into gap g (u not next to g): the distance change.
inline double relocateDistance(const MoveContext& c, const Endpoint& U, const Gap& g) {
  const int u = U.node;
  return U.bypass - U.toPred - U.toSucc + c.d(g.after, u) + c.d(u, g.before) - g.length;
}

// The loads of moving u from one route to another (they do not depend on the gap).
inline LoadChange relocateLoads(const MoveContext& c, int u, int fromRoute, int toRoute) {
  const int lu = c.solution().routeLoad(fromRoute), lv = c.solution().routeLoad(toRoute);
  const int q = c.demand(u);
  return {lu, lu - q, lv, lv + q};
}

// Moving u into gap g of another route.
inline InterRouteChange relocateChange(const MoveContext& c, const Endpoint& U, const Gap& g) {
  return {relocateDistance(c, U, g), relocateLoads(c, U.node, U.route, g.route)};
}

// The objective's change of moving u into gap g, or kNoMove.
inline double relocateCost(const MoveContext& c, const Endpoint& U, const Gap& g) {
  const int u = U.node;
  if (g.after == u || g.before == u || (U.route == g.route && g.after == U.pred)) return kNoMove;
  if (U.route == g.route) return relocateDistance(c, U, g);
  return c.price(relocateChange(c, U, g));
}

// Moves u after `after` in `route` (after = 0: at its start).
void applyRelocate(MoveContext& context, int u, int after, int route);

}  // namespace ails::solver

#include "solver/search/Swap.h"

namespace ails::solver {

InterRouteChange swapChange(const MoveContext& c, const Endpoint& U, const Endpoint& V) {
  const int u = U.node, v = V.node;
  const double distance =
      c.d(U.pred, v) + c.d(v, U.succ) + c.d(V.pred, u) + c.d(u, V.succ) - U.toPred - U.toSucc - V.toPred - V.toSucc;
  const int lu = c.solution().routeLoad(U.route), lv = c.solution().routeLoad(V.route);
  const int qu = c.demand(u), qv = c.demand(v);
  return {distance, lu, lu - qu + qv, lv, lv - qv + qu};
}

double swapCost(const MoveContext& c, const Endpoint& U, const Endpoint& V) {
  const int u = U.node, v = V.node;
  if (u == v) return kNoMove;
  if (U.route == V.route) {
    if (U.succ == v) return c.d(U.pred, v) + c.d(v, u) + c.d(u, V.succ) - U.toPred - U.toSucc - V.toSucc;
    if (V.succ == u) return c.d(V.pred, u) + c.d(u, v) + c.d(v, U.succ) - V.toPred - V.toSucc - U.toSucc;
  }
  const InterRouteChange change = swapChange(c, U, V);
  return U.route == V.route ? change.distance : c.price(change);
}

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

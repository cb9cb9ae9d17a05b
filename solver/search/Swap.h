#pragma once
// Swap: two customers exchange their places, in one route or between two.
// The evaluations are inline (called for every neighbour pair).

#include "solver/search/MoveContext.h"

namespace ails::solver {

// u and v, in different routes, exchanging their places: the distance change.
inline double swapDistance(const MoveContext& c, const Endpoint& U, const Endpoint& V) {
  const int u = U.node, v = V.node;
  return c.d(U.pred, v) + c.d(v, U.succ) + c.d(V.pred, u) + c.d(u, V.succ) - U.toPred - U.toSucc - V.toPred - V.toSucc;
}

// Their routes' loads.
inline LoadChange swapLoads(const MoveContext& c, int u, int uRoute, int v, int vRoute) {
  const int lu = c.solution().routeLoad(uRoute), lv = c.solution().routeLoad(vRoute);
  const int qu = c.demand(u), qv = c.demand(v);
  return {lu, lu - qu + qv, lv, lv - qv + qu};
}

inline InterRouteChange swapChange(const MoveContext& c, const Endpoint& U, const Endpoint& V) {
  return {swapDistance(c, U, V), swapLoads(c, U.node, U.route, V.node, V.route)};
}

// The objective's change of swapping u and v (same route or not), or kNoMove.
inline double swapCost(const MoveContext& c, const Endpoint& U, const Endpoint& V) {
  const int u = U.node, v = V.node;
  if (u == v) return kNoMove;
  if (U.route == V.route) {
    if (U.succ == v) return c.d(U.pred, v) + c.d(v, u) + c.d(u, V.succ) - U.toPred - U.toSucc - V.toSucc;
    if (V.succ == u) return c.d(V.pred, u) + c.d(u, v) + c.d(v, U.succ) - V.toPred - V.toSucc - U.toSucc;
  }
  const InterRouteChange change = swapChange(c, U, V);
  return U.route == V.route ? change.distance : c.price(change);
}

void applySwap(MoveContext& context, int u, int v);

}  // namespace ails::solver

#pragma once
// 2-opt within a route: the segment between u and v is reversed. The
// evaluation is inline (called for every neighbour pair).

#include "solver/search/MoveContext.h"

namespace ails::solver {

// Replaces the edges (a, a+) and (b, b+), a before b, by (a, b) and (a+, b+).
inline double twoOptCost(const MoveContext& c, const Endpoint& U, const Endpoint& V) {
  if (U.node == V.node || U.route != V.route) return kNoMove;
  const bool uFirst = c.solution().position(U.node) < c.solution().position(V.node);
  const Endpoint& a = uFirst ? U : V;
  const Endpoint& b = uFirst ? V : U;
  if (a.succ == b.node) return kNoMove;
  return c.d(a.node, b.node) + c.d(a.succ, b.succ) - a.toSucc - b.toSucc;
}

void applyTwoOpt(MoveContext& context, int u, int v);

}  // namespace ails::solver

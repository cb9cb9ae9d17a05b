#include "solver/search/TwoOpt.h"

#include <algorithm>

namespace ails::solver {

double twoOptCost(const MoveContext& c, const Endpoint& U, const Endpoint& V) {
  if (U.node == V.node || U.route != V.route) return kNoMove;
  const bool uFirst = c.solution().position(U.node) < c.solution().position(V.node);
  const Endpoint& a = uFirst ? U : V;
  const Endpoint& b = uFirst ? V : U;
  if (a.succ == b.node) return kNoMove;
  return c.d(a.node, b.node) + c.d(a.succ, b.succ) - a.toSucc - b.toSucc;
}

void applyTwoOpt(MoveContext& c, int u, int v) {
  WorkingSolution& s = c.solution();
  const int r = s.routeOf(u);
  const int from = std::min(s.position(u), s.position(v)) + 1;
  const int to = std::max(s.position(u), s.position(v));
  auto& nodes = s.mutableRoute(r);
  std::reverse(nodes.begin() + from, nodes.begin() + to + 1);
  s.refreshRoute(r);
}

}  // namespace ails::solver

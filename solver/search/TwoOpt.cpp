#include "solver/search/TwoOpt.h"

#include <algorithm>

namespace ails::solver {

void applyTwoOpt(MoveContext& c, int u, int v) {
  WorkingSolution& s = c.solution();
  const int r = s.routeOf(u);
  const int from = std::min(s.position(u), s.position(v)) + 1;
  const int to = std::max(s.position(u), s.position(v));
  auto& nodes = s.mutableRoute(r);
  std::reverse(nodes.begin() + from, nodes.begin() + to + 1);
  s.refreshRoute(r, from);
}

}  // namespace ails::solver

#include "solver/search/OrOpt.h"

#include <algorithm>
#include <vector>

namespace ails::solver {

int orOptLast(const MoveContext& c, int u, int length) {
  int last = u;
  for (int k = 1; k < length; ++k) {
    last = c.solution().succ(last);
    if (last == 0) return 0;
  }
  return last;
}

double orOptCost(const MoveContext& c, const Endpoint& U, int last, const Gap& g, bool reversed) {
  const WorkingSolution& s = c.solution();
  const int u = U.node;
  if (last == 0) return kNoMove;
  const int next = s.succ(last);
  if (U.route == g.route) {
    // The gap must lie outside the string and not be the string's own place.
    const int pu = s.position(u), pl = s.position(last);
    const int pa = g.after ? s.position(g.after) : -1;
    if (pa >= pu - 1 && pa <= pl) return kNoMove;
  }
  const int first = reversed ? last : u, end = reversed ? u : last;
  const double distance =
      c.d(U.pred, next) - U.toPred - c.d(last, next) + c.d(g.after, first) + c.d(end, g.before) - g.length;
  if (U.route == g.route) return distance;
  const int lu = s.routeLoad(U.route), lv = s.routeLoad(g.route);
  const int q = s.loadThrough(last) - U.loadThrough + c.demand(u);
  return c.price({distance, lu, lu - q, lv, lv + q});
}

void applyOrOpt(MoveContext& c, int u, int last, int after, int route, bool reversed) {
  WorkingSolution& s = c.solution();
  std::vector<int> string{u};
  while (string.back() != last) string.push_back(s.succ(string.back()));
  for (int w : string) s.remove(w);
  if (reversed) std::reverse(string.begin(), string.end());
  int previous = after;
  for (int w : string) {
    s.insertAfter(w, route, previous);
    previous = w;
  }
}

}  // namespace ails::solver

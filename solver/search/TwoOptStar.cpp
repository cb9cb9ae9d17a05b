#include "solver/search/TwoOptStar.h"

namespace ails::solver {

InterRouteChange twoOptStarChange(const MoveContext& c, const Endpoint& U, const Gap& g, bool reversed) {
  const int u = U.node, x = U.succ, v = g.after, y = g.before;
  const double distance =
      reversed ? c.d(u, v) + c.d(x, y) - U.toSucc - g.length : c.d(u, y) + c.d(v, x) - U.toSucc - g.length;
  const int l1 = c.solution().routeLoad(U.route), l2 = c.solution().routeLoad(g.route);
  const int cu = U.loadThrough, cv = g.loadThrough;
  const int n1 = reversed ? cu + cv : cu + l2 - cv;
  const int n2 = reversed ? l1 - cu + l2 - cv : cv + l1 - cu;
  return {distance, l1, n1, l2, n2};
}

double twoOptStarCost(const MoveContext& c, const Endpoint& U, const Gap& g, bool reversed) {
  if (U.route == g.route) return kNoMove;
  return c.price(twoOptStarChange(c, U, g, reversed));
}

void TwoOptStar::apply(MoveContext& c, int u, int v, int rv, bool reversed) {
  WorkingSolution& s = c.solution();
  const int ru = s.routeOf(u);
  const auto& r1 = s.route(ru);
  const auto& r2 = s.route(rv);
  const int cut1 = s.position(u) + 1, cut2 = v ? s.position(v) + 1 : 0;
  head1_.assign(r1.begin(), r1.begin() + cut1);
  tail1_.assign(r1.begin() + cut1, r1.end());
  head2_.assign(r2.begin(), r2.begin() + cut2);
  tail2_.assign(r2.begin() + cut2, r2.end());
  auto& first = s.mutableRoute(ru);
  auto& second = s.mutableRoute(rv);
  first = head1_;
  if (!reversed) {
    first.insert(first.end(), tail2_.begin(), tail2_.end());
    second = head2_;
    second.insert(second.end(), tail1_.begin(), tail1_.end());
  } else {
    first.insert(first.end(), head2_.rbegin(), head2_.rend());
    second.assign(tail1_.rbegin(), tail1_.rend());
    second.insert(second.end(), tail2_.begin(), tail2_.end());
  }
  s.refreshRoute(ru);
  s.refreshRoute(rv);
}

}  // namespace ails::solver

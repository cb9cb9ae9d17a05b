#include "solver/search/TwoOptStar.h"

namespace ails::solver {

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
  s.refreshRoute(ru, cut1);
  s.refreshRoute(rv, reversed ? 0 : cut2);  // reversed: the route starts with u's reversed tail
}

}  // namespace ails::solver

#pragma once
// 2-opt* between two routes: u's route is cut after u and the gap's route at
// the gap; the tails are exchanged (or, reversed, u's head meets the reversed
// head of the other route and the reversed tail of u's route meets the other tail).

#include "solver/search/MoveContext.h"

#include <vector>

namespace ails::solver {

// The cut after u against gap g of another route: the distance change (inline,
// as it is evaluated for every neighbour pair).
inline double twoOptStarDistance(const MoveContext& c, const Endpoint& U, const Gap& g, bool reversed) {
  const int u = U.node, x = U.succ, v = g.after, y = g.before;
  return reversed ? c.d(u, v) + c.d(x, y) - U.toSucc - g.length : c.d(u, y) + c.d(v, x) - U.toSucc - g.length;
}

// Its loads, from the load through each cut (u's, and the gap's `loadThrough`).
inline LoadChange twoOptStarLoads(const MoveContext& c, const Endpoint& U, int gapRoute, int gapLoadThrough,
                                  bool reversed) {
  const int l1 = c.solution().routeLoad(U.route), l2 = c.solution().routeLoad(gapRoute);
  const int cu = U.loadThrough, cv = gapLoadThrough;
  const int n1 = reversed ? cu + cv : cu + l2 - cv;
  const int n2 = reversed ? l1 - cu + l2 - cv : cv + l1 - cu;
  return {l1, n1, l2, n2};
}

inline InterRouteChange twoOptStarChange(const MoveContext& c, const Endpoint& U, const Gap& g, bool reversed) {
  return {twoOptStarDistance(c, U, g, reversed), twoOptStarLoads(c, U, g.route, g.loadThrough, reversed)};
}

inline double twoOptStarCost(const MoveContext& c, const Endpoint& U, const Gap& g, bool reversed) {
  if (U.route == g.route) return kNoMove;
  return c.price(twoOptStarChange(c, U, g, reversed));
}

class TwoOptStar {
 public:
  // Cuts after v in `route` (v = 0: before its first customer).
  void apply(MoveContext& context, int u, int v, int route, bool reversed);

 private:
  std::vector<int> head1_, tail1_, head2_, tail2_;  // reused, so a move allocates nothing
};

}  // namespace ails::solver

#pragma once
// 2-opt* between two routes: u's route is cut after u and the gap's route at
// the gap; the tails are exchanged (or, reversed, u's head meets the reversed
// head of the other route and the reversed tail of u's route meets the other tail).

#include "solver/search/MoveContext.h"

#include <vector>

namespace ails::solver {

// The cut after u against gap g of another route.
InterRouteChange twoOptStarChange(const MoveContext& context, const Endpoint& u, const Gap& g, bool reversed);
double twoOptStarCost(const MoveContext& context, const Endpoint& u, const Gap& g, bool reversed);

class TwoOptStar {
 public:
  // Cuts after v in `route` (v = 0: before its first customer).
  void apply(MoveContext& context, int u, int v, int route, bool reversed);

 private:
  std::vector<int> head1_, tail1_, head2_, tail2_;  // reused, so a move allocates nothing
};

}  // namespace ails::solver

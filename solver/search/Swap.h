#pragma once
// Swap: two customers exchange their places, in one route or between two.

#include "solver/search/MoveContext.h"

namespace ails::solver {

// u and v (in different routes) exchanging their places.
InterRouteChange swapChange(const MoveContext& context, const Endpoint& u, const Endpoint& v);
double swapCost(const MoveContext& context, const Endpoint& u, const Endpoint& v);
void applySwap(MoveContext& context, int u, int v);

}  // namespace ails::solver

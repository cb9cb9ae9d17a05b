#pragma once
// Swap: two customers exchange their places, in one route or between two.

#include "solver/search/MoveContext.h"

namespace ails::solver {

double swapCost(const MoveContext& context, const Endpoint& u, const Endpoint& v);
void applySwap(MoveContext& context, int u, int v);

}  // namespace ails::solver

#pragma once
// 2-opt within a route: the segment between u and v is reversed.

#include "solver/search/MoveContext.h"

namespace ails::solver {

// Replaces the edges (a, a+) and (b, b+), a before b, by (a, b) and (a+, b+).
double twoOptCost(const MoveContext& context, const Endpoint& u, const Endpoint& v);
void applyTwoOpt(MoveContext& context, int u, int v);

}  // namespace ails::solver

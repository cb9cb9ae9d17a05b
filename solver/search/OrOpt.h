#pragma once
// Or-opt: a string of two or three consecutive customers starting at u moves
// into an edge of the same or another route, in its order or reversed
// (HGS-CVRP's moves 2 and 3 with their reversals).

#include "solver/search/MoveContext.h"

namespace ails::solver {

// u and the customers after it in its route, `length` in all (2 or 3); 0 when the route is too short.
int orOptLast(const MoveContext& context, int u, int length);
// The objective's change of moving the string u..last into gap g, or kNoMove.
double orOptCost(const MoveContext& context, const Endpoint& u, int last, const Gap& g, bool reversed);
// Moves the string u..last after `after` in `route` (after = 0: at its start).
void applyOrOpt(MoveContext& context, int u, int last, int after, int route, bool reversed);

}  // namespace ails::solver

#pragma once
// Relocate: a customer leaves its place for an edge of the same or another route.

#include "solver/search/MoveContext.h"

namespace ails::solver {

// The objective's change of moving u into gap g, or kNoMove.
double relocateCost(const MoveContext& context, const Endpoint& u, const Gap& g);
// Moving u into gap g of another route (u not next to g).
InterRouteChange relocateChange(const MoveContext& context, const Endpoint& u, const Gap& g);
// Moves u after `after` in `route` (after = 0: at its start).
void applyRelocate(MoveContext& context, int u, int after, int route);

}  // namespace ails::solver

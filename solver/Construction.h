#pragma once
// The initial solution (paper, "Initialization"): ceil(sum q / Q) routes
// seeded by random customers, then the others in random order at their
// cheapest position, on a route with room (ConstructionRule::Room) or on any
// route (ConstructionRule::Ails2, AILS-II's ConstructSolution, whose excess the
// local search then repairs).

#include "solver/AilsParams.h"
#include "solver/NeighbourLists.h"
#include "solver/Random.h"
#include "solver/WorkingSolution.h"

namespace ails::solver {

void buildGreedySolution(WorkingSolution& solution, const NeighbourLists& neighbours, Random& random,
                         ConstructionRule rule = ConstructionRule::Room);

}  // namespace ails::solver

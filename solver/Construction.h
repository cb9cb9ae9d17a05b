#pragma once
// The initial solution (paper, "Initialization"): ceil(sum q / Q) routes
// seeded by random customers, then the others in random order at their
// cheapest capacity-feasible position.

#include "solver/NeighbourLists.h"
#include "solver/Random.h"
#include "solver/WorkingSolution.h"

namespace ails::solver {

void buildGreedySolution(WorkingSolution& solution, const NeighbourLists& neighbours, Random& random);

}  // namespace ails::solver

#pragma once
// The delta test every operator passes: on random (mostly infeasible)
// solutions, a move's predicted change of the penalised objective equals the
// change a full recomputation sees after applying it, and the incremental
// per-node arrays equal a rebuild.

#include "solver/search/LocalSearch.h"

#include <functional>
#include <string>
#include <vector>

namespace ails::test {

struct MoveCase {
  std::string name;
  solver::Instance instance;
};
// X-n101-k25 and two random instances (real and rounded distances).
const std::vector<MoveCase>& moveCases();

// A random move: (u, v) with v mostly a neighbour of u, v's route and any route.
struct RandomPair {
  int u, v, routeOfV, anyRoute;
};

using Evaluate = std::function<double(const solver::MoveContext&, const RandomPair&)>;
using Apply = std::function<void(solver::MoveContext&, const RandomPair&)>;

// Runs `trials` random solutions x 40 pairs per case; returns the number of
// finite predictions checked (the caller asks for enough of them).
int checkMoveDeltas(const std::string& what, const Evaluate& evaluate, const Apply& apply, int trials = 40);

}  // namespace ails::test

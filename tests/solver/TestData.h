#pragma once
// Shared fixtures: the bundled instances and random solutions for the tests.

#include "solver/Instance.h"
#include "solver/NeighbourLists.h"
#include "solver/Random.h"
#include "solver/Solution.h"
#include "solver/WorkingSolution.h"

#include <string>
#include <vector>

namespace ails::test {

std::string instancePath(const std::string& file);  // in the repository's instances/
solver::Instance readInstance(const std::string& file);
const solver::Instance& x101();
// Customers spread at random over `routes` routes, capacity ignored.
solver::Solution randomSolution(const solver::Instance& instance, int routes, solver::Random& random);
// A small random EUC_2D instance as CVRPLIB text.
std::string randomInstanceText(int customers, int capacity, std::uint64_t seed);

// The incremental per-node and per-route arrays of `s` (every customer routed) equal a rebuild from its routes.
void expectBookkeepingMatchesARebuild(const solver::WorkingSolution& s);

// X-n101-k25, its 100 nearest neighbours and a greedy solution (seed 5): what a ruin heuristic selects from.
struct GreedyX101 {
  GreedyX101();
  const solver::Instance& instance = x101();
  solver::NeighbourLists neighbours{instance, 100};
  solver::WorkingSolution solution{instance};
  solver::Random random{5};
};
// `omega` distinct customers of X-n101-k25.
void expectValidSelection(const std::vector<int>& selection, int omega);

}  // namespace ails::test

#pragma once
// An instance with its neighbour lists and the solution AILS starts from
// (greedy, then local search): what a ruin heuristic sees on its first call.
// The tools that run a heuristic outside a search (ails-dsl run, the tests,
// the benchmarks, the fuzzer) build one.

#include "solver/Instance.h"
#include "solver/NeighbourLists.h"
#include "solver/RuinHeuristic.h"
#include "solver/WorkingSolution.h"

#include <cstdint>

namespace ails::solver {

struct StartingState {
  // `polish` false stops after the greedy construction (a rougher state).
  StartingState(Instance instance, std::uint64_t seed, bool polish = true);
  // The lists and the solution point into the instance: a state stays where it was built.
  StartingState(const StartingState&) = delete;
  StartingState& operator=(const StartingState&) = delete;

  SolutionView view() const;

  Instance instance;
  NeighbourLists neighbours;
  WorkingSolution solution;
};

}  // namespace ails::solver

#include "solver/StartingState.h"

#include "solver/AilsParams.h"
#include "solver/Construction.h"
#include "solver/RuinHost.h"
#include "solver/search/LocalSearch.h"

#include <algorithm>

namespace ails::solver {
namespace {

// The rules the states were first made with, fixed so that a state (and the
// golden files and probe signatures built on it) stays put when the solver's
// defaults change.
AilsParams polishingRules() {
  AilsParams params;
  params.searchScope = SearchScope::ChangedRoutes;
  params.repair = RepairRule::Descent;
  params.swapStar = SwapStarRule::ExactShort;
  return params;
}

}  // namespace

StartingState::StartingState(Instance inst, std::uint64_t seed, bool polish)
    : instance(std::move(inst)),
      neighbours(instance, std::max(AilsParams{}.knnSize, AilsParams{}.varphi)),
      solution(instance) {
  Random random(seed);
  buildGreedySolution(solution, neighbours, random);
  if (polish) LocalSearch(instance, neighbours, polishingRules()).run(solution, random);
}

SolutionView StartingState::view() const { return makeSolutionView(solution, neighbours); }

}  // namespace ails::solver

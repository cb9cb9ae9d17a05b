#include "solver/StartingState.h"

#include "solver/AilsParams.h"
#include "solver/Construction.h"
#include "solver/RuinHost.h"
#include "solver/search/LocalSearch.h"

#include <algorithm>

namespace ails::solver {

StartingState::StartingState(Instance inst, std::uint64_t seed, bool polish)
    : instance(std::move(inst)),
      neighbours(instance, std::max(AilsParams{}.knnSize, AilsParams{}.varphi)),
      solution(instance) {
  Random random(seed);
  buildGreedySolution(solution, neighbours, random);
  if (polish) LocalSearch(instance, neighbours).run(solution, random);
}

SolutionView StartingState::view() const { return makeSolutionView(solution, neighbours); }

}  // namespace ails::solver

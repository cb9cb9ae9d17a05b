#include "solver/search/SwapStar.h"

#include "tests/solver/TestData.h"
#include "tests/solver/search/MoveCheck.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

class SwapStarModes : public ::testing::TestWithParam<bool> {};

TEST_P(SwapStarModes, PredictedChangeMatchesFullRecomputation) {
  AilsParams params;
  params.swapStar = GetParam() ? SwapStarRule::Granular : SwapStarRule::ExactShort;
  for (const MoveCase& c : moveCases()) {
    const Instance& inst = c.instance;
    NeighbourLists nb(inst, 40);
    Random random(7);
    int improving = 0;
    for (int trial = 0; trial < 60; ++trial) {
      WorkingSolution s(inst);
      s.assign(randomSolution(inst, 2 + random.below(8), random));
      for (int k = 0; k < 20; ++k) {
        const int r1 = random.below(s.numRoutes()), r2 = random.below(s.numRoutes());
        if (r1 == r2 || !s.routeSize(r1) || !s.routeSize(r2)) continue;
        WorkingSolution copy = s;
        LocalSearch ls(inst, nb, params);
        ls.attach(copy);
        const double before = ls.objective(copy);
        const double predicted = ls.swapStar().improve(ls.context(), r1, r2);
        EXPECT_LE(predicted, 0.0);
        ASSERT_NEAR(ls.objective(copy) - before, predicted, 1e-6 * before) << c.name;
        expectBookkeepingMatchesARebuild(copy);
        improving += predicted < 0;
      }
    }
    EXPECT_GT(improving, GetParam() ? 50 : 200) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(ExactAndGranular, SwapStarModes, ::testing::Bool());

}  // namespace
}  // namespace ails::test

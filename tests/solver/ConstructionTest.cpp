#include "solver/Construction.h"
#include "solver/SolutionChecker.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

TEST(Construction, GreedyIsFeasibleAndStartsFromTheMinimumRouteCount) {
  const Instance& x = x101();
  NeighbourLists nb(x, 100);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Random random(seed);
    WorkingSolution s(x);
    buildGreedySolution(s, nb, random);
    EXPECT_EQ(s.excess(), 0);
    EXPECT_EQ(s.unroutedCount(), 0);
    EXPECT_GE(s.numNonEmptyRoutes(), x.minRoutes());
    EXPECT_TRUE(checkSolution(x, s.toSolution(), s.cost()).feasible);
  }
}

}  // namespace
}  // namespace ails::test

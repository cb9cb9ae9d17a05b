#include "solver/search/TwoOptStar.h"

#include "tests/solver/search/MoveCheck.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

TEST(TwoOptStar, DeltaMatchesFullRecomputationBothWays) {
  for (bool reversed : {false, true}) {
    TwoOptStar move;
    const int afterV = checkMoveDeltas(
        reversed ? "reversed 2-opt*" : "2-opt*",
        [&](const MoveContext& c, const RandomPair& p) {
          return twoOptStarCost(c, c.endpoint(p.u), c.gapAfter(p.v, p.routeOfV), reversed);
        },
        [&](MoveContext& c, const RandomPair& p) { move.apply(c, p.u, p.v, p.routeOfV, reversed); });
    const int atStart = checkMoveDeltas(
        reversed ? "reversed 2-opt* at a route start" : "2-opt* at a route start",
        [&](const MoveContext& c, const RandomPair& p) {
          return twoOptStarCost(c, c.endpoint(p.u), c.routeStart(p.anyRoute), reversed);
        },
        [&](MoveContext& c, const RandomPair& p) { move.apply(c, p.u, 0, p.anyRoute, reversed); });
    EXPECT_GT(afterV, 1000);
    EXPECT_GT(atStart, 1000);
  }
}

}  // namespace
}  // namespace ails::test

#include "solver/search/OrOpt.h"

#include "tests/solver/search/MoveCheck.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

TEST(OrOpt, DeltaMatchesFullRecomputationForStringsOfTwoAndThreeBothWays) {
  for (int length : {2, 3})
    for (bool reversed : {false, true}) {
      const std::string what = "Or-opt of " + std::to_string(length) + (reversed ? ", reversed" : "");
      const int afterV = checkMoveDeltas(
          what,
          [&](const MoveContext& c, const RandomPair& p) {
            return orOptCost(c, c.endpoint(p.u), orOptLast(c, p.u, length), c.gapAfter(p.v, p.routeOfV), reversed);
          },
          [&](MoveContext& c, const RandomPair& p) {
            applyOrOpt(c, p.u, orOptLast(c, p.u, length), p.v, p.routeOfV, reversed);
          });
      const int atStart = checkMoveDeltas(
          what + " to a route start",
          [&](const MoveContext& c, const RandomPair& p) {
            return orOptCost(c, c.endpoint(p.u), orOptLast(c, p.u, length), c.routeStart(p.anyRoute), reversed);
          },
          [&](MoveContext& c, const RandomPair& p) {
            applyOrOpt(c, p.u, orOptLast(c, p.u, length), 0, p.anyRoute, reversed);
          });
      EXPECT_GT(afterV, 1000) << what;
      EXPECT_GT(atStart, 1000) << what;
    }
}

}  // namespace
}  // namespace ails::test

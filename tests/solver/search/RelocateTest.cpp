#include "solver/search/Relocate.h"

#include "tests/solver/search/MoveCheck.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

TEST(Relocate, DeltaMatchesFullRecomputation) {
  const int checked = checkMoveDeltas(
      "relocate",
      [](const MoveContext& c, const RandomPair& p) {
        return relocateCost(c, c.endpoint(p.u), c.gapAfter(p.v, p.routeOfV));
      },
      [](MoveContext& c, const RandomPair& p) { applyRelocate(c, p.u, p.v, p.routeOfV); });
  EXPECT_GT(checked, 1000);
}

TEST(Relocate, ToARouteStartDeltaMatchesFullRecomputation) {
  const int checked = checkMoveDeltas(
      "relocate to a route start",
      [](const MoveContext& c, const RandomPair& p) {
        return relocateCost(c, c.endpoint(p.u), c.routeStart(p.anyRoute));
      },
      [](MoveContext& c, const RandomPair& p) { applyRelocate(c, p.u, 0, p.anyRoute); });
  EXPECT_GT(checked, 1000);
}

}  // namespace
}  // namespace ails::test

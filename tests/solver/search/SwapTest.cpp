#include "solver/search/Swap.h"

#include "tests/solver/search/MoveCheck.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

TEST(Swap, DeltaMatchesFullRecomputation) {
  const int checked = checkMoveDeltas(
      "swap", [](const MoveContext& c, const RandomPair& p) { return swapCost(c, c.endpoint(p.u), c.endpoint(p.v)); },
      [](MoveContext& c, const RandomPair& p) { applySwap(c, p.u, p.v); });
  EXPECT_GT(checked, 1000);
}

}  // namespace
}  // namespace ails::test

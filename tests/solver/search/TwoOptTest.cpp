#include "solver/search/TwoOpt.h"

#include "tests/solver/search/MoveCheck.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

TEST(TwoOpt, DeltaMatchesFullRecomputation) {
  const int checked = checkMoveDeltas(
      "2-opt",
      [](const MoveContext& c, const RandomPair& p) { return twoOptCost(c, c.endpoint(p.u), c.endpoint(p.v)); },
      [](MoveContext& c, const RandomPair& p) { applyTwoOpt(c, p.u, p.v); }, 120);
  EXPECT_GT(checked, 300);  // only pairs in one route qualify
}

}  // namespace
}  // namespace ails::test

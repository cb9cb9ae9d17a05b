#include "solver/search/SwapStar.h"

#include "tests/solver/TestData.h"
#include "tests/solver/search/MoveCheck.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

enum class Mode { Exact, Granular, Seeded };  // Seeded: pairs from a random third of the customers only

class SwapStarModes : public ::testing::TestWithParam<Mode> {};

TEST_P(SwapStarModes, PredictedChangeMatchesFullRecomputation) {
  AilsParams params;
  params.swapStar = GetParam() == Mode::Granular ? SwapStarRule::Granular : SwapStarRule::ExactShort;
  for (const MoveCase& c : moveCases()) {
    const Instance& inst = c.instance;
    NeighbourLists nb(inst, 40);
    Random random(7);
    int improving = 0;
    for (int trial = 0; trial < 60; ++trial) {
      WorkingSolution s(inst);
      s.assign(randomSolution(inst, 2 + random.below(8), random));
      std::vector<char> seeds(inst.numNodes(), 0);
      for (int u = 1; u < inst.numNodes(); ++u) seeds[u] = random.below(3) == 0;
      for (int k = 0; k < 20; ++k) {
        const int r1 = random.below(s.numRoutes()), r2 = random.below(s.numRoutes());
        if (r1 == r2 || !s.routeSize(r1) || !s.routeSize(r2)) continue;
        WorkingSolution copy = s;
        LocalSearch ls(inst, nb, params);
        ls.attach(copy);
        const double before = ls.objective(copy);
        const double predicted =
            ls.swapStar().improve(ls.context(), r1, r2, GetParam() == Mode::Seeded ? &seeds : nullptr);
        EXPECT_LE(predicted, 0.0);
        ASSERT_NEAR(ls.objective(copy) - before, predicted, 1e-6 * before) << c.name;
        expectBookkeepingMatchesARebuild(copy);
        improving += predicted < 0;
      }
    }
    EXPECT_GT(improving, GetParam() == Mode::Exact ? 200 : 50) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(AllModes, SwapStarModes, ::testing::Values(Mode::Exact, Mode::Granular, Mode::Seeded));

// Without a seed no pair is tried, even where the exact SWAP* improves.
TEST(SwapStar, TriesNoPairWithoutASeed) {
  const MoveCase& c = moveCases().front();
  const Instance& inst = c.instance;
  NeighbourLists nb(inst, 40);
  Random random(11);
  const std::vector<char> noSeeds(inst.numNodes(), 0);
  int improvableWithout = 0;
  for (int trial = 0; trial < 40; ++trial) {
    WorkingSolution s(inst);
    s.assign(randomSolution(inst, 4, random));
    const int r1 = random.below(s.numRoutes()), r2 = random.below(s.numRoutes());
    if (r1 == r2) continue;
    WorkingSolution exact = s, seeded = s;
    LocalSearch a(inst, nb), b(inst, nb);
    a.attach(exact);
    b.attach(seeded);
    improvableWithout += a.swapStar().improve(a.context(), r1, r2) < 0;
    EXPECT_EQ(b.swapStar().improve(b.context(), r1, r2, &noSeeds), 0.0);
    EXPECT_EQ(seeded.toSolution().routes, s.toSolution().routes);
  }
  EXPECT_GT(improvableWithout, 10);
}

}  // namespace
}  // namespace ails::test

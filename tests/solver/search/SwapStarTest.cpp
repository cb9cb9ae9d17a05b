#include "solver/search/SwapStar.h"

#include "tests/solver/TestData.h"
#include "tests/solver/search/MoveCheck.h"

#include <gtest/gtest.h>

#include <algorithm>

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

// The SWAP* neighbourhood of two routes searched in full: u of r1 and v of r2
// exchanged, each at every position of the other's route, or one of them
// relocated to every position; the best change of the objective (0 if none).
double bestSwapStarByFullSearch(const LocalSearch& ls, const WorkingSolution& s, int r1, int r2) {
  const double before = ls.objective(s);
  double best = 0.0;
  auto tryEveryPosition = [&](int u, int v) {  // u to r2, v to r1; 0: no customer
    WorkingSolution t = s;
    if (u) t.remove(u);
    if (v) t.remove(v);
    const int positions2 = u ? t.routeSize(r2) + 1 : 1, positions1 = v ? t.routeSize(r1) + 1 : 1;
    for (int i = 0; i < positions2; ++i) {
      if (u) t.insertAt(u, r2, i);
      for (int j = 0; j < positions1; ++j) {
        if (v) t.insertAt(v, r1, j);
        best = std::min(best, ls.objective(t) - before);
        if (v) t.remove(v);
      }
      if (u) t.remove(u);
    }
  };
  for (int u : s.route(r1)) {
    tryEveryPosition(u, 0);
    for (int v : s.route(r2)) tryEveryPosition(u, v);
  }
  for (int v : s.route(r2)) tryEveryPosition(0, v);
  return best;
}

// Exact SWAP* (short routes) finds the best move of its neighbourhood: its
// three cached insertions per customer lose nothing (Vidal 2022), nor does
// its pruning, where distances keep the triangle inequality (real ones).
TEST(SwapStar, ExactFindsTheBestMoveOfAFullSearch) {
  const MoveCase& c = moveCases()[1];
  ASSERT_EQ(c.name, "random-real");
  const Instance& inst = c.instance;
  NeighbourLists nb(inst, 40);
  AilsParams params;
  params.swapStar = SwapStarRule::ExactShort;
  Random random(5);
  int improving = 0;
  for (int trial = 0; trial < 30; ++trial) {
    WorkingSolution s(inst);
    s.assign(randomSolution(inst, 3 + random.below(4), random));
    const int r1 = random.below(s.numRoutes()), r2 = random.below(s.numRoutes());
    if (r1 == r2) continue;
    WorkingSolution copy = s;
    LocalSearch ls(inst, nb, params);
    ls.attach(copy);
    const double best = bestSwapStarByFullSearch(ls, s, r1, r2);
    const double predicted = ls.swapStar().improve(ls.context(), r1, r2);
    EXPECT_NEAR(predicted, best < -kImprovement ? best : 0.0, 1e-6 * ls.objective(s)) << "trial " << trial;
    improving += best < -kImprovement;
  }
  EXPECT_GT(improving, 15);
}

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

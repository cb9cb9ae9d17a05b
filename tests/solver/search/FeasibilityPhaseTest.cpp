// AILS-II's feasibility phase: a step from scratch applies the move of least
// distance per unit of excess removed, as a brute force over the same moves
// sees it by applying each to a copy and recomputing cost and excess; the
// phase (which keeps each route's best move between steps) ends feasible,
// opening routes when it must.

#include "solver/search/FeasibilityPhase.h"

#include "solver/SolutionChecker.h"
#include "solver/search/LocalSearch.h"
#include "solver/search/Relocate.h"
#include "solver/search/Swap.h"
#include "tests/solver/TestData.h"
#include "tests/solver/search/MoveCheck.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>

namespace ails::test {
namespace {

using namespace solver;

long long excessOf(const Instance& inst, const Solution& solution) {
  long long excess = 0;
  for (const auto& route : solution.routes) {
    long long load = 0;
    for (int u : route) load += inst.demand(u);
    excess += std::max(0LL, load - inst.capacity());
  }
  return excess;
}

double recomputedCost(const Instance& inst, const Solution& solution) {
  double cost = 0;
  for (const auto& route : solution.routes) {
    int previous = 0;
    for (int u : route) cost += inst.dist(previous, u), previous = u;
    cost += inst.dist(previous, 0);
  }
  return cost;
}

// AILS-II's score of a move from its recomputed effect; infinity when it removes no excess.
double scoreOf(const Instance& inst, const WorkingSolution& before, const WorkingSolution& after) {
  const long long gain = excessOf(inst, before.toSolution()) - excessOf(inst, after.toSolution());
  if (gain <= 0) return std::numeric_limits<double>::infinity();
  const double cost = recomputedCost(inst, after.toSolution()) - recomputedCost(inst, before.toSolution());
  return (cost < 0 ? cost : cost + 1) / static_cast<double>(gain);
}

// The least score over the phase's moves, each applied to a copy of `s`.
double bruteForceBestScore(const Instance& inst, const NeighbourLists& nb, const WorkingSolution& s) {
  const int varphi = std::min(40, nb.k());
  double best = std::numeric_limits<double>::infinity();
  auto tryMove = [&](const std::function<void(MoveContext&, TwoOptStar&)>& move) {
    WorkingSolution copy = s;
    MoveContext context(inst);
    context.bind(copy);
    TwoOptStar twoOptStar;
    move(context, twoOptStar);
    best = std::min(best, scoreOf(inst, s, copy));
  };
  for (int r = 0; r < s.numRoutes(); ++r) {
    if (s.routeLoad(r) <= inst.capacity()) continue;
    for (int u : s.route(r)) {
      std::vector<std::pair<int, int>> gaps;  // (after, route) with room
      for (int k = 0; k < varphi; ++k) {
        const int v = nb.of(u)[k];
        const int rv = s.routeOf(v);
        if (rv == r || s.routeLoad(rv) > inst.capacity()) continue;
        gaps.push_back({v, rv});
        gaps.push_back({s.pred(v), rv});
        tryMove([&](MoveContext& c, TwoOptStar&) { applySwap(c, u, v); });
      }
      if (inst.dist(0, u) <= inst.dist(u, nb.of(u)[varphi - 1]))
        for (int other = 0; other < s.numRoutes(); ++other)
          if (other != r && s.routeLoad(other) <= inst.capacity()) gaps.push_back({0, other});
      for (const auto& [after, route] : gaps) {
        tryMove([&](MoveContext& c, TwoOptStar&) { applyRelocate(c, u, after, route); });
        for (bool reversed : {false, true})
          tryMove([&](MoveContext& c, TwoOptStar& t) { t.apply(c, u, after, route, reversed); });
      }
    }
  }
  return best;
}

TEST(FeasibilityPhase, EachStepIsTheBestMoveByRecomputationAndTheEndIsFeasible) {
  int stepsChecked = 0;
  for (const MoveCase& mc : moveCases()) {
    const Instance& inst = mc.instance;
    NeighbourLists nb(inst, 40);
    FeasibilityPhase phase(inst, nb, 40);
    Random random(11);
    for (int trial = 0; trial < 4; ++trial) {
      WorkingSolution s(inst);
      // More routes than the minimum, so that most start with room and some over capacity.
      s.assign(randomSolution(inst, inst.minRoutes() + 2 + random.below(4), random));
      MoveContext context(inst);
      context.bind(s);
      TwoOptStar twoOptStar;
      const long long startExcess = s.excess();
      int steps = 0;
      // The brute force is slow: the first 12 steps are compared (each from scratch, keeping no
      // moves), the rest run as the phase does, with the routes' kept moves.
      while (s.excess() > 0 && steps < 12) {
        // The lists hold 40 entries, so the phase and the brute force see the same neighbours.
        const double expected = bruteForceBestScore(inst, nb, s);
        const WorkingSolution before = s;
        ASSERT_TRUE(phase.step(context, twoOptStar, /*fresh=*/true)) << mc.name;
        if (expected < std::numeric_limits<double>::infinity()) {
          EXPECT_NEAR(scoreOf(inst, before, s), expected, 1e-9) << mc.name << " step " << steps;
          ++stepsChecked;
        }
        EXPECT_LT(s.excess(), before.excess()) << "a step must remove excess";
        ++steps;
      }
      steps += phase.run(context, twoOptStar);
      EXPECT_EQ(s.excess(), 0);
      EXPECT_LE(steps, startExcess);
      EXPECT_TRUE(checkSolution(inst, s.toSolution(), s.cost()).feasible) << mc.name;
      expectBookkeepingMatchesARebuild(s);
    }
  }
  EXPECT_GE(stepsChecked, 10) << stepsChecked;
}

// Every customer in one route: no other route has room, so the phase must open routes.
TEST(FeasibilityPhase, OpensRoutesWhenNoRouteHasRoom) {
  const Instance& inst = x101();
  NeighbourLists nb(inst, 40);
  FeasibilityPhase phase(inst, nb, 40);
  Solution all;
  all.routes.emplace_back();
  for (int u = 1; u <= inst.numCustomers(); ++u) all.routes[0].push_back(u);
  WorkingSolution s(inst);
  s.assign(all);
  MoveContext context(inst);
  context.bind(s);
  TwoOptStar twoOptStar;
  EXPECT_GT(phase.run(context, twoOptStar), 0);
  EXPECT_EQ(s.excess(), 0);
  EXPECT_TRUE(checkSolution(inst, s.toSolution(), s.cost()).feasible);
  expectBookkeepingMatchesARebuild(s);
}

// Under repair=ails2 the local search still ends feasible and bookkept.
TEST(FeasibilityPhase, LocalSearchWithThePhaseEndsFeasible) {
  AilsParams params;
  params.repair = RepairRule::Ails2Phase;
  for (const MoveCase& mc : moveCases()) {
    const Instance& inst = mc.instance;
    NeighbourLists nb(inst, 40);
    Random random(4);
    for (int trial = 0; trial < 4; ++trial) {
      WorkingSolution s(inst);
      s.assign(randomSolution(inst, 1 + random.below(4), random));
      s.markAllTouched();
      LocalSearch ls(inst, nb, params);
      ls.run(s, random);
      EXPECT_EQ(s.excess(), 0) << mc.name;
      EXPECT_GT(ls.stats().feasibilityPhase, 0);
      EXPECT_TRUE(checkSolution(inst, s.toSolution(), s.cost()).feasible);
      expectBookkeepingMatchesARebuild(s);
    }
  }
}

}  // namespace
}  // namespace ails::test

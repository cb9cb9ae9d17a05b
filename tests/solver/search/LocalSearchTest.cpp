// The local search ends feasible and at a local optimum of every operator.

#include "solver/search/LocalSearch.h"

#include "solver/SolutionChecker.h"
#include "solver/search/OrOpt.h"
#include "solver/search/Relocate.h"
#include "solver/search/Swap.h"
#include "solver/search/TwoOpt.h"
#include "solver/search/TwoOptStar.h"
#include "tests/solver/TestData.h"
#include "tests/solver/search/MoveCheck.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

// Under depot moves, also no improving move of a customer near the depot to any route start.
void expectLocalOptimum(const Instance& inst, const NeighbourLists& nb, WorkingSolution& s, const AilsParams& params) {
  const bool orOpt = params.orOpt == OrOptRule::On;
  LocalSearch ls(inst, nb);
  ls.attach(s);
  const MoveContext& c = ls.context();
  if (params.depotMoves == DepotMovesRule::On) {
    const std::vector<char> near = depotAmongNearest(inst, nb, params.varphi);
    for (int u = 1; u <= inst.numCustomers(); ++u)
      for (int r = 0; r < s.numRoutes() && near[u]; ++r) {
        if (r == s.routeOf(u)) continue;
        const Endpoint U = c.endpoint(u);
        const Gap start = c.routeStart(r);
        EXPECT_GE(relocateCost(c, U, start), -1e-6);
        EXPECT_GE(twoOptStarCost(c, U, start, false), -1e-6);
        EXPECT_GE(twoOptStarCost(c, U, start, true), -1e-6);
      }
  }
  for (int u = 1; u <= inst.numCustomers(); ++u)
    for (int k = 0; k < nb.k(); ++k) {
      const int v = nb.of(u)[k];
      const Endpoint U = c.endpoint(u), V = c.endpoint(v);
      const Gap afterV = c.gapAfter(v);
      EXPECT_GE(relocateCost(c, U, afterV), -1e-6);
      EXPECT_GE(swapCost(c, U, V), -1e-6);
      EXPECT_GE(twoOptCost(c, U, V), -1e-6);
      EXPECT_GE(twoOptStarCost(c, U, afterV, false), -1e-6);
      EXPECT_GE(twoOptStarCost(c, U, afterV, true), -1e-6);
      if (!orOpt) continue;
      for (int length : {2, 3})
        for (bool reversed : {false, true}) {
          EXPECT_GE(orOptCost(c, U, orOptLast(c, u, length), afterV, reversed), -1e-6);
        }
    }
  for (int r1 = 0; r1 < s.numRoutes(); ++r1)
    for (int r2 = r1 + 1; r2 < s.numRoutes(); ++r2) {
      WorkingSolution copy = s;
      LocalSearch other(inst, nb);
      other.attach(copy);
      other.swapStar().beginPhase();
      if (other.swapStar().sectorsOverlap(other.context(), r1, r2)) {
        EXPECT_GE(other.swapStar().improve(other.context(), r1, r2), -1e-6) << "SWAP* still improves";
      }
    }
}

// Every move choice, repair weight (of the descent's repair), Or-opt, depot-moves and intra-route setting, in the
// route scope with SWAP* over every pair of two routes (the scope and pairs whose passes reach a full
// local optimum).
class LocalSearchRules
    : public ::testing::TestWithParam<std::tuple<MoveChoice, RepairWeight, OrOptRule, DepotMovesRule, IntraRouteRule>> {
};

TEST_P(LocalSearchRules, ReachesAFeasibleLocalOptimumOfEveryMove) {
  AilsParams params;
  params.repair = RepairRule::Descent;  // the repair weights act only in the descent
  params.searchScope = SearchScope::ChangedRoutes;
  params.swapStar = SwapStarRule::ExactShort;
  std::tie(params.moveChoice, params.repairWeight, params.orOpt, params.depotMoves, params.intraRoute) = GetParam();
  for (const MoveCase& c : moveCases()) {
    const Instance& inst = c.instance;
    NeighbourLists nb(inst, 40);
    Random random(3);
    for (int trial = 0; trial < 5; ++trial) {
      WorkingSolution s(inst);
      s.assign(randomSolution(inst, 1 + random.below(4), random));
      s.markAllTouched();
      LocalSearch ls(inst, nb, params);
      const double start = ls.objective(s);
      ls.run(s, random);
      EXPECT_LT(ls.objective(s), start);
      EXPECT_EQ(s.excess(), 0) << c.name;
      EXPECT_TRUE(checkSolution(inst, s.toSolution(), s.cost()).feasible);
      expectBookkeepingMatchesARebuild(s);
      expectLocalOptimum(inst, nb, s, params);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllChoices, LocalSearchRules,
    ::testing::Combine(::testing::Values(MoveChoice::First, MoveChoice::BestPerNode),
                       ::testing::Values(RepairWeight::Graded, RepairWeight::Lexicographic, RepairWeight::Adaptive),
                       ::testing::Values(OrOptRule::Off, OrOptRule::On),
                       ::testing::Values(DepotMovesRule::Off, DepotMovesRule::On),
                       ::testing::Values(IntraRouteRule::Pooled, IntraRouteRule::AfterInterRoute)));

// After a ruin and recreate, the node scope searches only around the changed
// customers (with SWAP* over whole route pairs, or from those customers only):
// the result is feasible and its bookkeeping intact.
class NodeScope : public ::testing::TestWithParam<SwapStarRule> {};

TEST_P(NodeScope, RepairsAndImprovesAroundTheChangedCustomers) {
  for (const MoveCase& c : moveCases()) {
    const Instance& inst = c.instance;
    NeighbourLists nb(inst, 40);
    Random random(8);
    WorkingSolution s(inst);
    s.assign(randomSolution(inst, 3, random));
    s.markAllTouched();
    AilsParams params;
    params.searchScope = SearchScope::ChangedNodes;
    params.swapStar = GetParam();
    LocalSearch ls(inst, nb, params);
    ls.run(s, random);
    for (int trial = 0; trial < 30; ++trial) {
      s.beginJournal();
      s.clearChangedNodes();
      std::vector<int> removed;
      for (int k = 0; k < 8; ++k) {
        const int u = 1 + random.below(inst.numCustomers());
        if (s.contains(u)) s.remove(u), removed.push_back(u);
      }
      for (int u : removed) s.insertAt(u, random.below(s.numRoutes()), 0);
      ls.run(s, random);
      EXPECT_EQ(s.excess(), 0) << c.name;
      EXPECT_TRUE(checkSolution(inst, s.toSolution(), s.cost()).feasible);
      expectBookkeepingMatchesARebuild(s);
    }
    EXPECT_GT(ls.stats().swapStar, 0) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(SwapStarPairs, NodeScope,
                         ::testing::Values(SwapStarRule::ExactShort, SwapStarRule::Nodes, SwapStarRule::Seeds));

}  // namespace
}  // namespace ails::test

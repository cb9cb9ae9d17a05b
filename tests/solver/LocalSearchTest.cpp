// Every local-search delta against a full recomputation of the penalised
// objective, on random (mostly infeasible) solutions, and the incremental
// per-node arrays against a rebuild from scratch.

#include "solver/CvrplibReader.h"
#include "solver/LocalSearch.h"
#include "solver/SolutionChecker.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace ails::test {
namespace {

using namespace solver;

struct Case {
  std::string name;
  Instance instance;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"X-n101-k25", x101()});
  c.push_back({"random-real", parseCvrplib(randomInstanceText(60, 40, 11), "r.vrp", {false})});
  c.push_back({"random-rounded", parseCvrplib(randomInstanceText(30, 20, 12), "r.vrp")});
  return c;
}

// Applies `move` to a copy when `delta` is finite and compares.
void check(const Instance& instance, const NeighbourLists& nb, const WorkingSolution& base, const char* what,
           const std::function<double(LocalSearch&)>& delta, const std::function<void(LocalSearch&)>& apply,
           int& applied) {
  WorkingSolution copy = base;
  LocalSearch ls(instance, nb, 40);
  ls.attach(copy);
  const double predicted = delta(ls);
  if (!std::isfinite(predicted)) return;
  const double before = ls.objective(copy);
  apply(ls);
  const double after = ls.objective(copy);
  ASSERT_NEAR(after - before, predicted, 1e-6 * std::max(1.0, std::fabs(before))) << what;
  expectBookkeepingMatchesARebuild(copy);
  ++applied;
}

TEST(LocalSearchDelta, EveryMoveMatchesFullRecomputation) {
  for (const Case& c : cases()) {
    const Instance& inst = c.instance;
    NeighbourLists nb(inst, 40);
    Random random(99);
    int applied = 0;
    for (int trial = 0; trial < 60; ++trial) {
      WorkingSolution s(inst);
      s.assign(randomSolution(inst, 2 + random.below(8), random));
      s.addEmptyRoute();
      const int n = inst.numCustomers();
      for (int k = 0; k < 40; ++k) {
        const int u = 1 + random.below(n);
        const int v = random.below(3) ? nb.of(u)[random.below(nb.k())] : 1 + random.below(n);
        const int rv = s.routeOf(v);
        const int anyRoute = random.below(s.numRoutes());
        check(
            inst, nb, s, "relocate", [&](auto& ls) { return ls.relocateDelta(u, v, rv); },
            [&](auto& ls) { ls.applyRelocate(u, v, rv); }, applied);
        check(
            inst, nb, s, "relocate to route start", [&](auto& ls) { return ls.relocateDelta(u, 0, anyRoute); },
            [&](auto& ls) { ls.applyRelocate(u, 0, anyRoute); }, applied);
        check(
            inst, nb, s, "swap", [&](auto& ls) { return ls.swapDelta(u, v); }, [&](auto& ls) { ls.applySwap(u, v); },
            applied);
        check(
            inst, nb, s, "2-opt", [&](auto& ls) { return ls.twoOptDelta(u, v); },
            [&](auto& ls) { ls.applyTwoOpt(u, v); }, applied);
        for (bool reversed : {false, true}) {
          check(
              inst, nb, s, "2-opt*", [&](auto& ls) { return ls.twoOptStarDelta(u, v, rv, reversed); },
              [&](auto& ls) { ls.applyTwoOptStar(u, v, rv, reversed); }, applied);
          check(
              inst, nb, s, "2-opt* at route start",
              [&](auto& ls) { return ls.twoOptStarDelta(u, 0, anyRoute, reversed); },
              [&](auto& ls) { ls.applyTwoOptStar(u, 0, anyRoute, reversed); }, applied);
        }
        const int r1 = random.below(s.numRoutes()), r2 = random.below(s.numRoutes());
        if (r1 != r2 && s.routeSize(r1) && s.routeSize(r2)) {
          WorkingSolution copy = s;
          LocalSearch ls(inst, nb, 40);
          ls.attach(copy);
          const double before = ls.objective(copy);
          const double predicted = ls.swapStarMove(r1, r2);
          EXPECT_LE(predicted, 0.0);
          ASSERT_NEAR(ls.objective(copy) - before, predicted, 1e-6 * before) << "SWAP*";
          expectBookkeepingMatchesARebuild(copy);
          applied += predicted < 0;
        }
      }
    }
    EXPECT_GT(applied, 1000) << c.name;
  }
}

TEST(LocalSearch, ReachesAFeasibleLocalOptimumOfEveryMove) {
  for (const Case& c : cases()) {
    const Instance& inst = c.instance;
    NeighbourLists nb(inst, 40);
    Random random(3);
    for (int trial = 0; trial < 5; ++trial) {
      WorkingSolution s(inst);
      s.assign(randomSolution(inst, 1 + random.below(4), random));
      s.markAllTouched();
      LocalSearch ls(inst, nb, 40);
      const double start = ls.objective(s);
      ls.run(s, random);
      EXPECT_LT(ls.objective(s), start);
      EXPECT_EQ(s.excess(), 0) << c.name;
      EXPECT_TRUE(checkSolution(inst, s.toSolution(), s.cost()).feasible);
      expectBookkeepingMatchesARebuild(s);
      // No move of the granular neighbourhood improves any more.
      ls.attach(s);
      for (int u = 1; u <= inst.numCustomers(); ++u)
        for (int k = 0; k < nb.k(); ++k) {
          const int v = nb.of(u)[k];
          const int rv = s.routeOf(v);
          EXPECT_GE(ls.relocateDelta(u, v, rv), -1e-6);
          EXPECT_GE(ls.swapDelta(u, v), -1e-6);
          EXPECT_GE(ls.twoOptDelta(u, v), -1e-6);
          EXPECT_GE(ls.twoOptStarDelta(u, v, rv, false), -1e-6);
          EXPECT_GE(ls.twoOptStarDelta(u, v, rv, true), -1e-6);
        }
      for (int r1 = 0; r1 < s.numRoutes(); ++r1)
        for (int r2 = r1 + 1; r2 < s.numRoutes(); ++r2) {
          WorkingSolution copy = s;
          ls.attach(copy);
          ls.computeSectors();
          if (ls.sectorsOverlap(r1, r2)) {
            EXPECT_GE(ls.swapStarMove(r1, r2), -1e-6) << "SWAP* still improves";
          }
        }
    }
  }
}

}  // namespace
}  // namespace ails::test

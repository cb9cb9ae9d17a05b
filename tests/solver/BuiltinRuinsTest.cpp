#include "solver/BuiltinRuins.h"
#include "solver/RuinHost.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace ails::test {
namespace {

using namespace solver;

TEST(BuiltinRuins, ConcentricTakesTheNearestNeighboursOfOneCustomer) {
  GreedyX101 f;
  RuinHost host(f.neighbours);
  RuinStats stats;
  ConcentricRuin concentric;
  const auto selection = host.select(concentric, f.solution, 12, f.random, stats);
  expectValidSelection(selection, 12);
  const int centre = selection[0];
  for (int i = 1; i < 12; ++i) EXPECT_EQ(selection[i], f.neighbours.of(centre)[i - 1]);
  EXPECT_EQ(stats.underfilled, 0);
}

TEST(BuiltinRuins, SequentialTakesStringsOfConsecutiveCustomers) {
  GreedyX101 f;
  RuinHost host(f.neighbours);
  RuinStats stats;
  SequentialRuin sequential;
  for (int omega : {1, 5, 30, 100}) {
    const auto selection = host.select(sequential, f.solution, omega, f.random, stats);
    expectValidSelection(selection, omega);
    // Every selected customer but a string's first follows its predecessor in the selection
    // along its route (wrapping over the depot).
    int breaks = 0;
    for (std::size_t i = 1; i < selection.size(); ++i) {
      int next = f.solution.succ(selection[i - 1]);
      if (next == 0) next = f.solution.route(f.solution.routeOf(selection[i - 1])).front();
      breaks += next != selection[i];
    }
    EXPECT_LE(breaks, omega / 2 + 1);
  }
  EXPECT_EQ(stats.underfilled, 0);
}

TEST(BuiltinRuins, CentredConcentricKeepsTheCentreAndTakesItsNearest) {
  GreedyX101 f;
  RuinHost host(f.neighbours);
  RuinStats stats;
  CentredConcentricRuin concentric;
  ConcentricRuin removingCentre;
  Random twin = f.random;
  const auto selection = host.select(concentric, f.solution, 12, f.random, stats);
  expectValidSelection(selection, 12);
  SelectionBuffer withCentre;
  removingCentre.select(makeSolutionView(f.solution, f.neighbours), 12, twin, withCentre);
  const int centre = withCentre[0];  // the same draw: both pick the same centre
  for (int i = 0; i < 12; ++i) EXPECT_EQ(selection[i], f.neighbours.of(centre)[i]);
  EXPECT_EQ(std::count(selection.begin(), selection.end(), centre), 0);
}

// Against AILS-II's own procedure, from the same random draws: routes as
// lists from which each taken customer is really removed, each string the
// current successors of its start until omega or the start itself.
std::vector<int> sequentialByRemoval(const solver::WorkingSolution& solution, int omega, Random& random) {
  std::vector<std::vector<int>> routes;
  for (int r = 0; r < solution.numRoutes(); ++r) routes.push_back(solution.route(r));
  const int n = solution.instance().numCustomers();
  std::vector<char> taken(n + 1, 0);
  std::vector<int> out;
  while (static_cast<int>(out.size()) < omega) {
    int start = 1 + random.below(n);
    while (taken[start]) start = 1 + random.below(n);
    auto& route = routes[solution.routeOf(start)];
    for (;;) {
      const auto at = std::find(route.begin(), route.end(), start) - route.begin();
      const int next = route[(at + 1) % route.size()];
      taken[next] = 1;
      out.push_back(next);
      route.erase(std::find(route.begin(), route.end(), next));
      if (next == start || static_cast<int>(out.size()) >= omega) break;
    }
  }
  return out;
}

TEST(BuiltinRuins, JumpingSequentialIsAilsTwosRemovalWalk) {
  GreedyX101 f;
  JumpingSequentialRuin sequential;
  for (int omega : {1, 5, 30, 60, 100}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      Random random(seed), twin(seed);
      SelectionBuffer selection;
      sequential.select(makeSolutionView(f.solution, f.neighbours), omega, random, selection);
      EXPECT_EQ(selection.toVector(), sequentialByRemoval(f.solution, omega, twin))
          << "omega " << omega << " seed " << seed;
      expectValidSelection(selection.toVector(), omega);
    }
  }
}

// With omega = n the first string never stops before it is back at its start:
// it empties its whole route.
TEST(BuiltinRuins, JumpingSequentialEmptiesARouteWhenOmegaAllows) {
  GreedyX101 f;
  JumpingSequentialRuin sequential;
  SelectionBuffer selection;
  sequential.select(makeSolutionView(f.solution, f.neighbours), f.instance.numCustomers(), f.random, selection);
  const int route = f.solution.routeOf(selection[0]);
  const int length = f.solution.routeSize(route);
  ASSERT_GE(static_cast<int>(selection.size()), length);
  for (int i = 0; i < length; ++i) EXPECT_EQ(f.solution.routeOf(selection[i]), route) << i;
}

}  // namespace
}  // namespace ails::test

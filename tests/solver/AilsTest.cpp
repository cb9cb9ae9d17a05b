#include "solver/Ails.h"
#include "solver/BuiltinRuins.h"
#include "solver/SolutionChecker.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

SearchResult solve(std::uint64_t seed, long long iterations) {
  const Instance& x = x101();
  NeighbourLists nb(x, 100);
  ConcentricRuin concentric;
  SequentialRuin sequential;
  Ails ails(x, nb, AilsParams{}, {&concentric, &sequential}, seed);
  StopRule stop;
  stop.iterations = iterations;
  return ails.run(stop);
}

TEST(EndToEnd, SolvesXn101k25CloseToTheBestKnownAndTheCheckerAgrees) {
  const Instance& x = x101();
  NeighbourLists nb(x, 100);
  ConcentricRuin concentric;
  SequentialRuin sequential;
  Ails ails(x, nb, AilsParams{}, {&concentric, &sequential}, 1);
  StopRule stop;
  stop.iterations = 5000;
  const SearchResult r = ails.run(stop);
  const CheckReport check = checkSolution(x, r.best, r.cost);
  ASSERT_TRUE(check.feasible) << (check.violations.empty() ? "" : check.violations.front());
  EXPECT_LE(r.cost, r.initialCost);
  EXPECT_LT(100.0 * (r.cost - 27591) / 27591, 1.0);  // BKS 27591
  EXPECT_EQ(r.ruins.size(), 2u);
  EXPECT_EQ(r.ruins[0].uses + r.ruins[1].uses, 5000);
  EXPECT_EQ(r.ruins[0].faults.underfilled + r.ruins[1].faults.underfilled, 0);
}

TEST(EndToEnd, TargetCostStopsTheSearch) {
  const Instance& x = x101();
  NeighbourLists nb(x, 100);
  ConcentricRuin concentric;
  Ails ails(x, nb, AilsParams{}, {&concentric}, 4);
  StopRule stop;
  stop.iterations = 100000;
  stop.targetCost = 28500;
  const SearchResult r = ails.run(stop);
  EXPECT_LE(r.cost, 28500);
  EXPECT_LT(r.iterations, 100000);
}

TEST(Determinism, SameSeedAndIterationLimitGiveTheIdenticalSolution) {
  const SearchResult a = solve(17, 400), b = solve(17, 400);
  EXPECT_EQ(a.best.routes, b.best.routes);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.iterationOfBest, b.iterationOfBest);
  EXPECT_EQ(a.iterations, 400);
}

TEST(Determinism, DifferentSeedsExploreDifferently) {
  const SearchResult a = solve(1, 200), b = solve(2, 200);
  EXPECT_NE(a.best.routes, b.best.routes);
}

}  // namespace
}  // namespace ails::test

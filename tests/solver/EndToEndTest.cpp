#include "TestData.h"
#include "solver/Ails.h"
#include "solver/BuiltinRuins.h"
#include "solver/SolutionChecker.h"

#include <gtest/gtest.h>

using namespace ails::solver;

TEST(EndToEnd, SolvesXn101k25CloseToTheBestKnownAndTheCheckerAgrees) {
  const Instance& x = ails::test::x101();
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
  const Instance& x = ails::test::x101();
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

#include "solver/SolutionChecker.h"
#include "solver/SolutionIo.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

bool mentions(const CheckReport& r, const std::string& fragment) {
  for (const auto& v : r.violations)
    if (v.find(fragment) != std::string::npos) return true;
  return false;
}

TEST(Checker, AcceptsTheBestKnownSolutionAndRecomputesItsCost) {
  const SolutionFile bks = readSolution(instancePath("X-n101-k25.sol"));
  const CheckReport r = checkSolution(x101(), bks.solution, bks.cost);
  EXPECT_TRUE(r.feasible);
  EXPECT_DOUBLE_EQ(r.cost, 27591);
  EXPECT_EQ(r.routes, 26);
}

TEST(Checker, RejectsEachKindOfViolation) {
  const Instance& x = x101();
  const Solution good = readSolution(instancePath("X-n101-k25.sol")).solution;

  Solution missing = good;
  const int dropped = missing.routes[0].back();
  missing.routes[0].pop_back();
  EXPECT_TRUE(mentions(checkSolution(x, missing), "customer " + std::to_string(dropped) + " is not visited"));

  Solution twice = good;
  twice.routes[1].push_back(twice.routes[0][0]);
  EXPECT_TRUE(mentions(checkSolution(x, twice), "visited 2 times"));

  Solution outOfRange = good;
  outOfRange.routes[0].push_back(101);
  EXPECT_TRUE(mentions(checkSolution(x, outOfRange), "outside 1..100"));
  Solution depot = good;
  depot.routes[0].push_back(0);
  EXPECT_TRUE(mentions(checkSolution(x, depot), "outside 1..100"));

  Solution overloaded = good;
  for (std::size_t r = 1; r < 4; ++r)
    overloaded.routes[0].insert(overloaded.routes[0].end(), good.routes[r].begin(), good.routes[r].end());
  overloaded.routes.erase(overloaded.routes.begin() + 1, overloaded.routes.begin() + 4);
  EXPECT_TRUE(mentions(checkSolution(x, overloaded), "over capacity 206"));

  const CheckReport wrongCost = checkSolution(x, good, 27590.0);
  EXPECT_FALSE(wrongCost.feasible);
  EXPECT_TRUE(mentions(wrongCost, "claimed cost"));
}

TEST(Checker, CostIsTheSumOfRouteEdgesThroughTheDepot) {
  const Instance& x = x101();
  Solution s{{{1}, {2, 3}}};
  for (int c = 4; c <= 100; ++c) s.routes.push_back({c});
  double expected = 2 * x.dist(0, 1) + x.dist(0, 2) + x.dist(2, 3) + x.dist(3, 0);
  for (int c = 4; c <= 100; ++c) expected += 2 * x.dist(0, c);
  EXPECT_DOUBLE_EQ(checkSolution(x, s).cost, expected);
}

}  // namespace
}  // namespace ails::test

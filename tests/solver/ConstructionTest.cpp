#include "solver/Construction.h"
#include "solver/CvrplibReader.h"
#include "solver/SolutionChecker.h"
#include "solver/search/LocalSearch.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace ails::test {
namespace {

using namespace solver;

// 80 customers of demand 4 or 5 (360 in all) and capacity 100: 4 routes at least, and while fewer than 380 units
// are routed some route has room for any customer, so the greedy never needs a fifth.
Instance roomyInstance() {
  Random random(3);
  std::ostringstream text;
  text << "NAME : roomy\nTYPE : CVRP\nDIMENSION : 81\nEDGE_WEIGHT_TYPE : EUC_2D\nCAPACITY : 100\nNODE_COORD_SECTION\n";
  for (int i = 1; i <= 81; ++i) text << i << ' ' << random.below(1000) << ' ' << random.below(1000) << '\n';
  text << "DEMAND_SECTION\n1 0\n";
  for (int i = 2; i <= 81; ++i) text << i << ' ' << 4 + i % 2 << '\n';
  text << "DEPOT_SECTION\n1\n-1\nEOF\n";
  return parseCvrplib(text.str(), "roomy.vrp");
}

TEST(Construction, GreedyIsFeasible) {
  const Instance& x = x101();
  NeighbourLists nb(x, 100);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Random random(seed);
    WorkingSolution s(x);
    buildGreedySolution(s, nb, random);
    EXPECT_EQ(s.excess(), 0);
    EXPECT_EQ(s.unroutedCount(), 0);
    EXPECT_GE(s.numNonEmptyRoutes(), x.minRoutes());
    EXPECT_TRUE(checkSolution(x, s.toSolution(), s.cost()).feasible);
  }
}

TEST(Construction, StartsFromTheMinimumRouteCount) {
  const Instance roomy = roomyInstance();
  ASSERT_EQ(roomy.minRoutes(), 4);
  NeighbourLists nb(roomy, 40);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Random random(seed);
    WorkingSolution s(roomy);
    buildGreedySolution(s, nb, random);
    EXPECT_EQ(s.numRoutes(), 4) << "seed " << seed;
    EXPECT_EQ(s.numNonEmptyRoutes(), 4) << "seed " << seed;
    EXPECT_EQ(s.excess(), 0);
  }
}

// Routes are numbered in the order they were opened, and loads only grow: when route r beyond the minimum was opened
// for one of its customers, every earlier route was (and stays) too full for that customer.
TEST(Construction, OpensARouteBeyondTheMinimumOnlyForACustomerThatFitsNowhere) {
  const Instance& x = x101();
  NeighbourLists nb(x, 100);
  int extraRoutes = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Random random(seed);
    WorkingSolution s(x);
    buildGreedySolution(s, nb, random);
    for (int r = x.minRoutes(); r < s.numRoutes(); ++r) {
      ++extraRoutes;
      int largest = 0;
      for (int u : s.route(r)) largest = std::max(largest, x.demand(u));
      for (int earlier = 0; earlier < r; ++earlier)
        EXPECT_GT(s.routeLoad(earlier), x.capacity() - largest) << "seed " << seed << " route " << r;
    }
  }
  EXPECT_GT(extraRoutes, 0) << "X-n101-k25 is tight enough that the greedy needs more than the minimum";
}

// AILS-II's construction keeps the minimum route count whatever the loads, so on the tight X-n101-k25 it ends over
// capacity, and the local search's repair (the feasibility phase, and with repair=descent the penalised descent)
// makes it feasible.
TEST(Construction, Ails2IgnoresCapacityAndTheLocalSearchRepairsIt) {
  const Instance& x = x101();
  NeighbourLists nb(x, 100);
  for (RepairRule repair : {RepairRule::Ails2Phase, RepairRule::Descent})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Random random(seed);
      WorkingSolution s(x);
      buildGreedySolution(s, nb, random, ConstructionRule::Ails2);
      EXPECT_EQ(s.numRoutes(), x.minRoutes());
      EXPECT_EQ(s.unroutedCount(), 0);
      EXPECT_GT(s.excess(), 0) << "seed " << seed;
      AilsParams params;
      params.repair = repair;
      LocalSearch(x, nb, params).run(s, random);
      EXPECT_EQ(s.excess(), 0) << "seed " << seed;
      EXPECT_TRUE(checkSolution(x, s.toSolution(), s.cost()).feasible) << "seed " << seed;
    }
}

}  // namespace
}  // namespace ails::test

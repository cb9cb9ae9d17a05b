#include "solver/CvrplibReader.h"
#include "solver/Recreate.h"
#include "solver/SolutionChecker.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace ails::test {
namespace {

using namespace solver;

// Customer 1 at (0, 10) has customer 2 at distance 1 and customers 3 and 4 at distance 2, on either side of it:
// next to 2 it costs 1, between 3 and 4 nothing.
const char* kFourCustomers =
    "NAME : four\nTYPE : CVRP\nDIMENSION : 5\nEDGE_WEIGHT_TYPE : EUC_2D\nCAPACITY : 10\n"
    "NODE_COORD_SECTION\n1 0 0\n2 0 10\n3 1 10\n4 -2 10\n5 2 10\n"
    "DEMAND_SECTION\n1 0\n2 1\n3 1\n4 1\n5 1\nDEPOT_SECTION\n1\n-1\nEOF\n";

// Takes `count` distinct random customers out of `s`.
std::vector<int> removeRandomCustomers(WorkingSolution& s, int count, Random& random) {
  std::vector<int> customers(s.instance().numCustomers());
  std::iota(customers.begin(), customers.end(), 1);
  shuffle(customers, random);
  customers.resize(count);
  for (int u : customers) s.remove(u);
  return customers;
}

// Inserts customer 1 into routes {2} and {3, 4} of the four-customer instance.
WorkingSolution recreateFirstCustomer(const Instance& four, InsertionRule rule) {
  NeighbourLists nb(four, 3);
  WorkingSolution s(four);
  s.assign(Solution{{{2}, {3, 4}}});
  std::vector<int> removed{1};
  Random random(1);
  Recreate(nb, 3).insertAll(s, removed, rule, random);
  return s;
}

TEST(Recreate, PutsEveryRemovedCustomerBackAndLeavesTheOthersInOrder) {
  for (const InsertionRule rule : {InsertionRule::Distance, InsertionRule::Cost}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      GreedyX101 f;
      Random random(seed);
      std::vector<int> removed = removeRandomCustomers(f.solution, 30, random);
      const Solution before = f.solution.toSolution();
      const int routesBefore = f.solution.numRoutes();
      Recreate(f.neighbours, 40).insertAll(f.solution, removed, rule, random);
      ASSERT_EQ(f.solution.unroutedCount(), 0);
      std::vector<int> sortedRemoved = removed;
      std::sort(sortedRemoved.begin(), sortedRemoved.end());
      // The routes without the reinserted customers are the routes before.
      Solution kept = f.solution.toSolution();
      for (auto& route : kept.routes)
        std::erase_if(route, [&](int u) { return std::binary_search(sortedRemoved.begin(), sortedRemoved.end(), u); });
      std::erase_if(kept.routes, [](const auto& route) { return route.empty(); });
      EXPECT_EQ(kept.routes, before.routes) << "seed " << seed;
      EXPECT_EQ(f.solution.numRoutes(), routesBefore) << "a route was opened with customers routed";
    }
  }
}

// SISR's recreate: everyone back, the other customers in order, and less
// excess than AILS-II's capacity-blind insertion leaves on the same ruins.
TEST(Recreate, SisrPutsEveryoneBackAndPrefersPositionsWithRoom) {
  long long sisrExcess = 0, ails2Excess = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    for (const RecreateRule rule : {RecreateRule::Sisr, RecreateRule::Ails2}) {
      GreedyX101 f;
      Random random(seed);
      std::vector<int> removed = removeRandomCustomers(f.solution, 30, random);
      std::vector<int> sortedRemoved = removed;
      std::sort(sortedRemoved.begin(), sortedRemoved.end());
      const Solution before = f.solution.toSolution();
      Recreate(f.neighbours, 40, rule).insertAll(f.solution, removed, InsertionRule::Cost, random);
      ASSERT_EQ(f.solution.unroutedCount(), 0);
      expectBookkeepingMatchesARebuild(f.solution);
      Solution kept = f.solution.toSolution();
      for (auto& route : kept.routes)
        std::erase_if(route, [&](int u) { return std::binary_search(sortedRemoved.begin(), sortedRemoved.end(), u); });
      std::erase_if(kept.routes, [](const auto& route) { return route.empty(); });
      EXPECT_EQ(kept.routes, before.routes) << "seed " << seed;
      (rule == RecreateRule::Sisr ? sisrExcess : ails2Excess) += f.solution.excess();
    }
  }
  EXPECT_LT(sisrExcess, ails2Excess);
}

TEST(Recreate, CostAndLoadsAgreeWithAFullRecomputation) {
  for (const InsertionRule rule : {InsertionRule::Distance, InsertionRule::Cost}) {
    GreedyX101 f;
    Random random(8);
    std::vector<int> removed = removeRandomCustomers(f.solution, 60, random);
    Recreate(f.neighbours, 40).insertAll(f.solution, removed, rule, random);
    expectBookkeepingMatchesARebuild(f.solution);
    const CheckReport check = checkSolution(f.instance, f.solution.toSolution());
    EXPECT_NEAR(check.cost, f.solution.cost(), 1e-6);
    long long excess = 0;
    for (int r = 0; r < f.solution.numRoutes(); ++r)
      excess += std::max(0, f.solution.routeLoad(r) - f.instance.capacity());
    EXPECT_EQ(f.solution.excess(), excess);
  }
}

TEST(Recreate, TheSameSeedGivesTheSameSolution) {
  auto recreated = [](std::uint64_t seed) {
    GreedyX101 f;
    Random removal(3);
    std::vector<int> removed = removeRandomCustomers(f.solution, 40, removal);
    Random random(seed);
    Recreate(f.neighbours, 40).insertAll(f.solution, removed, InsertionRule::Cost, random);
    return f.solution.toSolution().routes;
  };
  EXPECT_EQ(recreated(11), recreated(11));
  EXPECT_NE(recreated(11), recreated(12));
}

TEST(Recreate, DistanceRuleInsertsNextToTheNearestRoutedNeighbourOnly) {
  const Instance four = parseCvrplib(kFourCustomers, "four.vrp");
  const WorkingSolution s = recreateFirstCustomer(four, InsertionRule::Distance);
  EXPECT_EQ(s.routeOf(1), s.routeOf(2));
  EXPECT_EQ(s.routeSize(s.routeOf(1)), 2);
}

TEST(Recreate, CostRuleTakesTheCheapestPositionAmongTheNearestNeighbours) {
  const Instance four = parseCvrplib(kFourCustomers, "four.vrp");
  const WorkingSolution s = recreateFirstCustomer(four, InsertionRule::Cost);
  EXPECT_EQ(s.route(s.routeOf(1)), (std::vector<int>{3, 1, 4}));
}

TEST(Recreate, IgnoresCapacity) {
  const Instance pair = parseCvrplib(
      "NAME : pair\nTYPE : CVRP\nDIMENSION : 3\nEDGE_WEIGHT_TYPE : EUC_2D\nCAPACITY : 10\n"
      "NODE_COORD_SECTION\n1 0 0\n2 0 10\n3 10 0\nDEMAND_SECTION\n1 0\n2 6\n3 6\nDEPOT_SECTION\n1\n-1\nEOF\n",
      "pair.vrp");
  NeighbourLists nb(pair, 1);
  WorkingSolution s(pair);
  s.assign(Solution{{{1}}});
  std::vector<int> removed{2};
  Random random(1);
  Recreate(nb, 1).insertAll(s, removed, InsertionRule::Cost, random);
  EXPECT_EQ(s.numRoutes(), 1);
  EXPECT_EQ(s.excess(), 2);
}

// Only the first customer finds nothing routed; every later one has a routed customer to go next to.
TEST(Recreate, IntoAnEmptySolutionTheFirstCustomerOpensTheOnlyRoute) {
  const Instance& x = x101();
  NeighbourLists nb(x, 10);
  WorkingSolution s(x);
  std::vector<int> all(x.numCustomers());
  std::iota(all.begin(), all.end(), 1);
  Random random(4);
  Recreate(nb, 10).insertAll(s, all, InsertionRule::Distance, random);
  ASSERT_EQ(s.numRoutes(), 1);
  EXPECT_EQ(s.routeSize(0), x.numCustomers());
  long long totalDemand = 0;
  for (int c : all) totalDemand += x.demand(c);
  EXPECT_EQ(s.excess(), totalDemand - x.capacity());
  expectBookkeepingMatchesARebuild(s);
}

TEST(Recreate, OfferingKeepsTheCheaperSideOfTheCustomer) {
  const Instance four = parseCvrplib(kFourCustomers, "four.vrp");
  WorkingSolution s(four);
  s.assign(Solution{{{2}, {3, 4}}});
  InsertionChoice best;
  offerInsertionsAround(s, 1, 4, best);  // before 4, that is between 3 and 4, costs nothing; after it 2
  EXPECT_EQ(best.cost, 0);
  EXPECT_EQ(best.route, s.routeOf(4));
  EXPECT_EQ(best.position, 1);
  offerInsertionsAround(s, 1, 2, best);  // 1 on either side of 2: not cheaper
  EXPECT_EQ(best.route, s.routeOf(4));
  InsertionChoice nearTwo;
  offerInsertionsAround(s, 1, 2, nearTwo);
  EXPECT_EQ(nearTwo.cost, 1);
  EXPECT_EQ(nearTwo.route, s.routeOf(2));
}

TEST(Shuffle, IsAPermutationThatDependsOnlyOnTheSeed) {
  std::vector<int> identity(50);
  std::iota(identity.begin(), identity.end(), 0);
  auto shuffled = [&](std::uint64_t seed) {
    std::vector<int> v = identity;
    Random random(seed);
    shuffle(v, random);
    return v;
  };
  std::vector<int> a = shuffled(1);
  EXPECT_EQ(a, shuffled(1));
  EXPECT_NE(a, shuffled(2));
  EXPECT_NE(a, identity);
  std::sort(a.begin(), a.end());
  EXPECT_EQ(a, identity);
}

}  // namespace
}  // namespace ails::test

#include "TestData.h"

#include "solver/Construction.h"
#include "solver/CvrplibReader.h"
#include "solver/Recreate.h"

#include <gtest/gtest.h>

#include <numeric>
#include <set>
#include <sstream>

namespace ails::test {

std::string instancePath(const std::string& file) { return std::string(AILS_INSTANCES_DIR) + "/" + file; }

solver::Instance readInstance(const std::string& file) { return solver::readCvrplib(instancePath(file)); }

const solver::Instance& x101() {
  static const solver::Instance instance = solver::readCvrplib(instancePath("X-n101-k25.vrp"));
  return instance;
}

solver::Solution randomSolution(const solver::Instance& instance, int routes, solver::Random& random) {
  std::vector<int> customers(instance.numCustomers());
  std::iota(customers.begin(), customers.end(), 1);
  solver::shuffle(customers, random);
  solver::Solution s;
  s.routes.resize(routes);
  for (int c : customers) s.routes[random.below(routes)].push_back(c);
  return s;
}

std::string randomInstanceText(int customers, int capacity, std::uint64_t seed) {
  solver::Random random(seed);
  std::ostringstream out;
  out << "NAME : random" << seed << "\nTYPE : CVRP\nDIMENSION : " << customers + 1
      << "\nEDGE_WEIGHT_TYPE : EUC_2D\nCAPACITY : " << capacity << "\nNODE_COORD_SECTION\n";
  for (int i = 1; i <= customers + 1; ++i) out << i << ' ' << random.below(1000) << ' ' << random.below(1000) << '\n';
  out << "DEMAND_SECTION\n1 0\n";
  for (int i = 2; i <= customers + 1; ++i) out << i << ' ' << 1 + random.below(capacity / 3) << '\n';
  out << "DEPOT_SECTION\n1\n-1\nEOF\n";
  return out.str();
}

GreedyX101::GreedyX101() { buildGreedySolution(solution, neighbours, random); }

void expectBookkeepingMatchesARebuild(const solver::WorkingSolution& s) {
  solver::WorkingSolution fresh(s.instance());
  fresh.assign(s.toSolution());
  EXPECT_NEAR(fresh.cost(), s.cost(), 1e-6);
  EXPECT_EQ(fresh.excess(), s.excess());
  for (int u = 1; u < s.instance().numNodes(); ++u) {
    ASSERT_TRUE(s.contains(u));
    EXPECT_EQ(s.pred(u), fresh.pred(u));
    EXPECT_EQ(s.succ(u), fresh.succ(u));
    EXPECT_EQ(s.loadThrough(u), fresh.loadThrough(u));
    EXPECT_EQ(s.route(s.routeOf(u))[s.position(u)], u);
  }
  for (int r = 0; r < s.numRoutes(); ++r) {
    const std::vector<int>& nodes = s.route(r);
    int load = 0;
    for (int u : nodes) load += s.instance().demand(u);
    EXPECT_EQ(s.routeLoad(r), load);
    EXPECT_EQ(s.routeSizeArray()[r], static_cast<int>(nodes.size()));
    EXPECT_EQ(s.routeFirstArray()[r], nodes.empty() ? 0 : nodes.front());
  }
}

void expectValidSelection(const std::vector<int>& selection, int omega) {
  EXPECT_EQ(static_cast<int>(selection.size()), omega);
  std::set<int> distinct(selection.begin(), selection.end());
  EXPECT_EQ(distinct.size(), selection.size());
  for (int c : selection) EXPECT_TRUE(c >= 1 && c <= 100) << c;
}

}  // namespace ails::test

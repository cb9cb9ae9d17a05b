// The undo log against a copy taken when it began: after random changes of
// every kind, rollBack() restores the solution exactly and the edge distance
// from the changed routes equals the full one; the changed-node list names
// exactly the customers moved or given new neighbours.

#include "solver/WorkingSolution.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

#include <set>

namespace ails::test {
namespace {

using namespace solver;

// One random change: a removal and reinsertion, a reversal, a reversal of a
// route's tail refreshed from where it starts, a new route or a compaction.
// Returns the customer removed and reinserted, if any.
int randomChange(WorkingSolution& s, Random& random) {
  const int n = s.instance().numCustomers();
  const int u = 1 + random.below(n);
  switch (random.below(5)) {
    case 0: {
      s.remove(u);
      const int r = random.below(s.numRoutes());
      s.insertAt(u, r, random.below(s.routeSize(r) + 1));
      return u;
    }
    case 1: {
      auto& nodes = s.mutableRoute(s.routeOf(u));
      std::reverse(nodes.begin(), nodes.end());
      s.refreshRoute(s.routeOf(u));
      return 0;
    }
    case 2: {
      s.remove(u);
      s.insertAt(u, s.addEmptyRoute(), 0);
      return u;
    }
    case 3: {
      const int r = s.routeOf(u);
      auto& nodes = s.mutableRoute(r);
      const int from = random.below(static_cast<int>(nodes.size()) + 1);
      std::reverse(nodes.begin() + from, nodes.end());
      s.refreshRoute(r, from);
      return 0;
    }
    default: s.removeEmptyRoutes(); return 0;
  }
}

void expectSameSolution(const WorkingSolution& a, const WorkingSolution& b) {
  ASSERT_EQ(a.numRoutes(), b.numRoutes());
  for (int r = 0; r < a.numRoutes(); ++r) EXPECT_EQ(a.route(r), b.route(r)) << "route " << r;
  EXPECT_NEAR(a.cost(), b.cost(), 1e-6);
  expectBookkeepingMatchesARebuild(a);
}

TEST(WorkingSolutionJournal, RollBackRestoresAndEdgeDistanceMatchesTheFullOne) {
  const Instance& inst = x101();
  Random random(17);
  WorkingSolution s(inst);
  s.assign(randomSolution(inst, 12, random));
  for (int trial = 0; trial < 300; ++trial) {
    const WorkingSolution start = s;
    s.beginJournal();
    const int changes = random.below(12);
    for (int k = 0; k < changes; ++k) randomChange(s, random);
    EXPECT_EQ(s.edgeDistanceToJournalStart(), s.edgeDistance(start)) << "trial " << trial;
    if (random.below(2)) {
      s.rollBack();
      expectSameSolution(s, start);
    } else {
      expectBookkeepingMatchesARebuild(s);  // kept: the next journal starts from here
    }
  }
}

TEST(WorkingSolutionJournal, ChangedNodesAreTheMovedAndThoseWithNewNeighbours) {
  const Instance& inst = x101();
  Random random(4);
  WorkingSolution s(inst);
  s.assign(randomSolution(inst, 10, random));
  for (int trial = 0; trial < 200; ++trial) {
    const WorkingSolution before = s;
    s.clearChangedNodes();
    std::set<int> expected;
    if (const int moved = randomChange(s, random)) {
      // The moved customer and its old neighbours, whose links changed when it
      // left even if it went back to the same place.
      for (int w : {moved, before.pred(moved), before.succ(moved)})
        if (w) expected.insert(w);
    }
    for (int u = 1; u <= inst.numCustomers(); ++u)
      if (s.pred(u) != before.pred(u) || s.succ(u) != before.succ(u)) expected.insert(u);
    const std::set<int> reported(s.changedNodes().begin(), s.changedNodes().end());
    EXPECT_EQ(reported, expected) << "trial " << trial;
    expectBookkeepingMatchesARebuild(s);
  }
}

}  // namespace
}  // namespace ails::test

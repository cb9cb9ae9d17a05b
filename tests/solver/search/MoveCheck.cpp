#include "tests/solver/search/MoveCheck.h"

#include "solver/CvrplibReader.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ails::test {

using namespace solver;

const std::vector<MoveCase>& moveCases() {
  static const std::vector<MoveCase> cases = [] {
    std::vector<MoveCase> c;
    c.push_back({"X-n101-k25", x101()});
    c.push_back({"random-real", parseCvrplib(randomInstanceText(60, 40, 11), "r.vrp", {false})});
    c.push_back({"random-rounded", parseCvrplib(randomInstanceText(30, 20, 12), "r.vrp")});
    return c;
  }();
  return cases;
}

int checkMoveDeltas(const std::string& what, const Evaluate& evaluate, const Apply& apply, int trials) {
  int checked = 0;
  for (const MoveCase& c : moveCases()) {
    const Instance& inst = c.instance;
    NeighbourLists nb(inst, 40);
    Random random(99);
    for (int trial = 0; trial < trials; ++trial) {
      WorkingSolution base(inst);
      base.assign(randomSolution(inst, 2 + random.below(8), random));
      base.addEmptyRoute();
      const int n = inst.numCustomers();
      for (int k = 0; k < 40; ++k) {
        RandomPair p;
        p.u = 1 + random.below(n);
        p.v = random.below(3) ? nb.of(p.u)[random.below(nb.k())] : 1 + random.below(n);
        p.routeOfV = base.routeOf(p.v);
        p.anyRoute = random.below(base.numRoutes());
        WorkingSolution copy = base;
        LocalSearch ls(inst, nb);
        ls.attach(copy);
        const double predicted = evaluate(ls.context(), p);
        if (!std::isfinite(predicted)) continue;
        const double before = ls.objective(copy);
        apply(ls.context(), p);
        const double after = ls.objective(copy);
        EXPECT_NEAR(after - before, predicted, 1e-6 * std::max(1.0, std::fabs(before))) << what << " on " << c.name;
        expectBookkeepingMatchesARebuild(copy);
        ++checked;
      }
    }
  }
  return checked;
}

}  // namespace ails::test

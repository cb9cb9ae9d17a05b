#include "solver/BuiltinRuins.h"
#include "solver/RuinHost.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ails::test

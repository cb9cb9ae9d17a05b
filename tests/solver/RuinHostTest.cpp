#include "TestData.h"
#include "solver/BuiltinRuins.h"
#include "solver/Construction.h"
#include "solver/RuinHost.h"

#include <gtest/gtest.h>

#include <set>

using namespace ails::solver;

namespace {

// Returns whatever it was given: the host must cope with any of it.
class ScriptedRuin : public RuinHeuristic {
 public:
  explicit ScriptedRuin(std::vector<int> output) : output_(std::move(output)) {}
  std::string name() const override { return "scripted"; }
  int select(const SolutionView&, int, Random&, std::vector<int>& selected) override {
    selected.insert(selected.end(), output_.begin(), output_.end());
    return 0;
  }

 private:
  std::vector<int> output_;
};

struct Fixture {
  const Instance& instance = ails::test::x101();
  NeighbourLists neighbours{instance, 100};
  WorkingSolution solution{instance};
  Random random{5};
  Fixture() { buildGreedySolution(solution, neighbours, random); }
};

void expectValid(const std::vector<int>& selection, int omega) {
  EXPECT_EQ(static_cast<int>(selection.size()), omega);
  std::set<int> distinct(selection.begin(), selection.end());
  EXPECT_EQ(distinct.size(), selection.size());
  for (int c : selection) EXPECT_TRUE(c >= 1 && c <= 100) << c;
}

}  // namespace

TEST(RuinHost, DropsInvalidIdsAndCompletesShortSelections) {
  Fixture f;
  RuinHost host(f.neighbours);
  RuinStats stats;
  ScriptedRuin hostile({0, -5, 101, 1 << 30, 7, 7, 7, 8});
  const auto& selection = host.select(hostile, f.solution, 10, f.random, stats);
  expectValid(selection, 10);
  EXPECT_EQ(selection[0], 7);
  EXPECT_EQ(selection[1], 8);
  EXPECT_EQ(stats.invalidIds, 6);
  EXPECT_EQ(stats.underfilled, 1);
  EXPECT_EQ(stats.fallbackCustomers, 8);
}

TEST(RuinHost, TruncatesOverlongSelectionsAndClampsOmega) {
  Fixture f;
  RuinHost host(f.neighbours);
  RuinStats stats;
  std::vector<int> all;
  for (int c = 1; c <= 100; ++c) all.push_back(c);
  ScriptedRuin greedy(all);
  expectValid(host.select(greedy, f.solution, 5, f.random, stats), 5);
  expectValid(host.select(greedy, f.solution, 1000, f.random, stats), 100);
  expectValid(host.select(greedy, f.solution, -3, f.random, stats), 1);
  EXPECT_EQ(stats.underfilled, 0);
}

TEST(BuiltinRuins, ConcentricTakesTheNearestNeighboursOfOneCustomer) {
  Fixture f;
  RuinHost host(f.neighbours);
  RuinStats stats;
  ConcentricRuin concentric;
  const auto selection = host.select(concentric, f.solution, 12, f.random, stats);
  expectValid(selection, 12);
  const int centre = selection[0];
  for (int i = 1; i < 12; ++i) EXPECT_EQ(selection[i], f.neighbours.of(centre)[i - 1]);
  EXPECT_EQ(stats.underfilled, 0);
}

TEST(BuiltinRuins, SequentialTakesStringsOfConsecutiveCustomers) {
  Fixture f;
  RuinHost host(f.neighbours);
  RuinStats stats;
  SequentialRuin sequential;
  for (int omega : {1, 5, 30, 100}) {
    const auto selection = host.select(sequential, f.solution, omega, f.random, stats);
    expectValid(selection, omega);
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

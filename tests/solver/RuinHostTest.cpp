#include "solver/RuinHost.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

// Returns whatever it was given: the host must cope with any of it.
class ScriptedRuin : public RuinHeuristic {
 public:
  explicit ScriptedRuin(std::vector<int> output) : output_(std::move(output)) {}
  std::string name() const override { return "scripted"; }
  int select(const SolutionView&, int, Random&, SelectionBuffer& selected) override {
    for (int c : output_) selected.push_back(c);
    return 0;
  }

 private:
  std::vector<int> output_;
};

TEST(RuinHost, DropsInvalidIdsAndCompletesShortSelections) {
  GreedyX101 f;
  RuinHost host(f.neighbours);
  RuinStats stats;
  ScriptedRuin hostile({0, -5, 101, 1 << 30, 7, 7, 7, 8});
  const auto& selection = host.select(hostile, f.solution, 10, f.random, stats);
  expectValidSelection(selection, 10);
  EXPECT_EQ(selection[0], 7);
  EXPECT_EQ(selection[1], 8);
  EXPECT_EQ(stats.invalidIds, 6);
  EXPECT_EQ(stats.underfilled, 1);
  EXPECT_EQ(stats.fallbackCustomers, 8);
}

TEST(RuinHost, TruncatesOverlongSelectionsAndClampsOmega) {
  GreedyX101 f;
  RuinHost host(f.neighbours);
  RuinStats stats;
  std::vector<int> all;
  for (int c = 1; c <= 100; ++c) all.push_back(c);
  ScriptedRuin greedy(all);
  expectValidSelection(host.select(greedy, f.solution, 5, f.random, stats), 5);
  expectValidSelection(host.select(greedy, f.solution, 1000, f.random, stats), 100);
  expectValidSelection(host.select(greedy, f.solution, -3, f.random, stats), 1);
  EXPECT_EQ(stats.underfilled, 0);
}

}  // namespace
}  // namespace ails::test

#include "TestData.h"
#include "solver/Ails.h"
#include "solver/BuiltinRuins.h"

#include <gtest/gtest.h>

using namespace ails::solver;

namespace {
SearchResult solve(std::uint64_t seed, long long iterations) {
  const Instance& x = ails::test::x101();
  NeighbourLists nb(x, 100);
  ConcentricRuin concentric;
  SequentialRuin sequential;
  Ails ails(x, nb, AilsParams{}, {&concentric, &sequential}, seed);
  StopRule stop;
  stop.iterations = iterations;
  return ails.run(stop);
}
}  // namespace

TEST(Determinism, SameSeedAndIterationLimitGiveTheIdenticalSolution) {
  const SearchResult a = solve(17, 400), b = solve(17, 400);
  EXPECT_EQ(a.best.routes, b.best.routes);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.iterationOfBest, b.iterationOfBest);
  EXPECT_EQ(a.iterations, 400);
}

TEST(Determinism, DifferentSeedsExploreDifferently) {
  const SearchResult a = solve(1, 200), b = solve(2, 200);
  EXPECT_NE(a.best.routes, b.best.routes);
}

#include "solver/InputError.h"
#include "solver/SolutionIo.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

TEST(SolutionIo, WritesCvrplibFormatAndReadsItBack) {
  const Solution s{{{3, 1}, {}, {2}}};
  const std::string text = formatSolution(s, 42);
  EXPECT_EQ(text, "Route #1: 3 1\nRoute #2: 2\nCost 42\n");
  const SolutionFile back = parseSolution(text, "t.sol");
  ASSERT_EQ(back.solution.routes.size(), 2u);
  EXPECT_EQ(back.solution.routes[0], (std::vector<int>{3, 1}));
  EXPECT_EQ(*back.cost, 42);
  EXPECT_EQ(formatCost(1234.5), "1234.5");
}

TEST(SolutionIo, ReadsCostWithOrWithoutAColonAndIgnoresOtherKeys) {
  const SolutionFile file =
      parseSolution("Route #1: 2 1\n\n  Cost:27591\nTime 3.2\nVehicles: 25\nsolver : x y\n", "t.sol");
  EXPECT_EQ(*file.cost, 27591);
  EXPECT_EQ(file.ignoredKeys, (std::vector<std::string>{"Time", "Vehicles", "solver"}));
  EXPECT_EQ(*parseSolution("Route #1: 1\ncost 12.5\n", "t.sol").cost, 12.5);
  EXPECT_FALSE(parseSolution("Route #1: 1\n", "t.sol").cost);
}

TEST(SolutionIo, ReadsCrlfAndRejectsMalformedLinesWithTheirLineNumber) {
  EXPECT_EQ(parseSolution("Route #1: 1 2\r\nCost 7\r\n", "t.sol").solution.routes[0].size(), 2u);
  auto message = [](const std::string& text) {
    try {
      parseSolution(text, "t.sol");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("Route #1: 1 x\n"), "t.sol:1: expected a customer number, found 'x'");
  EXPECT_EQ(message("Route #1: 1\nCost abc\n"), "t.sol:2: expected a number after 'Cost', found 'abc'");
  EXPECT_EQ(message("Route #1: 1\nhello\n"),
            "t.sol:2: expected 'Route #k: ...', 'Cost N' or 'key: value', found 'hello'");
  EXPECT_EQ(message("Route #1: 1\n2 3\n"), "t.sol:2: expected 'Route #k: ...', 'Cost N' or 'key: value', found '2 3'");
  EXPECT_EQ(message("Route #1: 1\nCost:\n"),
            "t.sol:2: expected 'Route #k: ...', 'Cost N' or 'key: value', found 'Cost:'");
  EXPECT_EQ(message("Route #1: 1\n: 5\n"), "t.sol:2: expected 'Route #k: ...', 'Cost N' or 'key: value', found ': 5'");
  EXPECT_EQ(message("Route #1: 1\nCost 5\nCost: 6\n"), "t.sol:3: a second Cost line");
  EXPECT_EQ(message("Cost 5\n"), "t.sol: no routes");
  EXPECT_EQ(message("Route 1 2\n"), "t.sol:1: expected 'Route #k: customers...'");
}

}  // namespace
}  // namespace ails::test

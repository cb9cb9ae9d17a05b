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
  EXPECT_EQ(message("Route #1: 1\nhello\n"), "t.sol:2: expected 'Route #k: ...' or 'Cost N', found 'hello'");
  EXPECT_EQ(message("Cost 5\n"), "t.sol: no routes");
  EXPECT_EQ(message("Route 1 2\n"), "t.sol:1: expected 'Route #k: customers...'");
}

}  // namespace
}  // namespace ails::test

// Files as the field writes them: instances in the CVRPLIB and the vrplib
// package's style, solutions as vrplib writes them, and our own output read back.
#include "solver/CvrplibReader.h"
#include "solver/SolutionChecker.h"
#include "solver/SolutionIo.h"

#include <gtest/gtest.h>

#include <string>

namespace ails::test {
namespace {

using namespace solver;

std::string dataFile(const std::string& name) { return std::string(AILS_TEST_DATA_DIR) + "/" + name; }

// Each fixture instance is the same five nodes: routes {1 2} and {3 4} cost 5+5+10 and 5+10+5.
const std::string kInstances[] = {"vrplib-style.vrp", "cvrplib-style.vrp", "explicit-display.vrp"};

TEST(FieldFormats, ReadsInstancesInTheCvrplibAndTheVrplibStyle) {
  for (const auto& name : kInstances) {
    SCOPED_TRACE(name);
    const Instance instance = readCvrplib(dataFile(name));
    EXPECT_EQ(instance.numCustomers(), 4);
    EXPECT_EQ(instance.capacity(), 10);
    EXPECT_EQ(instance.demand(4), 6);
    EXPECT_DOUBLE_EQ(instance.dist(0, 1), 5.0);
    EXPECT_DOUBLE_EQ(instance.dist(3, 4), 10.0);
    EXPECT_TRUE(instance.hasCoordinates());
  }
  // The display coordinates draw an explicit instance; its distances come from the matrix.
  const Instance shown = readCvrplib(dataFile("explicit-display.vrp"));
  EXPECT_DOUBLE_EQ(shown.x(2), 200.0);
  EXPECT_DOUBLE_EQ(shown.dist(1, 3), 3.0);
}

TEST(FieldFormats, ReadsSolutionsAsVrplibWritesThem) {
  const SolutionFile plain = readSolution(dataFile("vrplib-cost.sol"));
  EXPECT_EQ(*plain.cost, 40);
  EXPECT_TRUE(plain.ignoredKeys.empty());
  const SolutionFile keyed = readSolution(dataFile("vrplib-cost-colon.sol"));
  EXPECT_EQ(*keyed.cost, 40);
  EXPECT_EQ(keyed.ignoredKeys, (std::vector<std::string>{"Time", "Vehicles"}));
  EXPECT_EQ(keyed.solution.routes, plain.solution.routes);
  for (const auto& name : kInstances) {
    SCOPED_TRACE(name);
    const CheckReport report = checkSolution(readCvrplib(dataFile(name)), keyed.solution, keyed.cost);
    EXPECT_TRUE(report.feasible) << (report.violations.empty() ? "" : report.violations.front());
    EXPECT_EQ(report.cost, 40);
  }
}

TEST(FieldFormats, TheSolversOwnOutputReadsBackTheSame) {
  const SolutionFile original = readSolution(dataFile("vrplib-cost-colon.sol"));
  const std::string written = formatSolution(original.solution, *original.cost);
  EXPECT_EQ(written, "Route #1: 1 2\nRoute #2: 3 4\nCost 40\n");
  const SolutionFile back = parseSolution(written, "back.sol");
  EXPECT_EQ(back.solution.routes, original.solution.routes);
  EXPECT_EQ(back.cost, original.cost);
}

}  // namespace
}  // namespace ails::test

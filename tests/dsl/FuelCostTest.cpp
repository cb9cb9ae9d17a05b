// Fuel that measures work: the charge of a loop iteration is the size of one
// pass through its body, built-ins weighted by cost, and both back ends fault
// at the same iteration with the same fuel used.

#include "dsl/Builtins.h"
#include "dsl/FuelCost.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace dsl;

const Stmt& firstLoop(const Block& block) {
  for (const auto& s : block)
    if (s->kind == Stmt::Kind::While || s->kind == Stmt::Kind::For) return *s;
  throw std::logic_error("no loop");
}

std::int64_t loopCost(const std::string& body) {
  std::string errors;
  const auto program = compileText("ruin costs() {\n    let x = 0.5\n    let i = 1\n" + body + "\n}\n", &errors);
  if (!program) throw std::logic_error(errors);
  return firstLoop(program->program.body).fuelCost;
}

TEST(FuelCostTest, AnIterationCostsItsStatementsAndExpressions) {
  // The back edge (1) and `i += 1` (the statement and its literal).
  EXPECT_EQ(loopCost("for k in range(0, 3) { i += 1 }"), 1 + 2);
  // The next test of the condition (`x < 1.0`: 3 nodes), then `x = x * 2.0` (4 nodes).
  EXPECT_EQ(loopCost("while x < 1.0 { x = x * 2.0 }"), 1 + 3 + 4);
}

TEST(FuelCostTest, BuiltinsCostWhatTheyCost) {
  const std::int64_t plain = loopCost("for k in range(0, 3) { x = x + 1.0 }");
  const std::int64_t exp = loopCost("for k in range(0, 3) { x = exp(x) }");
  EXPECT_EQ(exp - plain, builtinFuelCost(BuiltinId::Exp) - 2) << "exp(x) against x + 1.0";
  EXPECT_GT(builtinFuelCost(BuiltinId::Offer), builtinFuelCost(BuiltinId::Select)) << "an offer pays for its sort";
}

TEST(FuelCostTest, BothBranchesAreChargedAndNestedLoopsOnlyTheirSetUp) {
  const std::int64_t branches = loopCost("for k in range(0, 3) { if x > 0.5 { x = 1.0 } else { x = 2.0 } }");
  EXPECT_EQ(branches, 1 + (1 + 3) + 2 + 2);
  // The inner loop's header (statement, two arguments) is charged to the
  // outer iteration; its body is charged by its own back edges.
  const std::int64_t outer = loopCost("for k in range(0, 3) { for j in range(0, 5) { x = exp(exp(x)) } }");
  EXPECT_EQ(outer, 1 + 3);
}

TEST(FuelCostTest, AHelperCalledInALoopAddsItsStraightLineBodyToTheLoop) {
  std::string errors;
  const auto program = compileText(
      "fn far(c: customer) -> float {\n"
      "    for n in neighbours(c) {\n"
      "        select(n)\n"
      "    }\n"
      "    return dist(c, depot()) + 1.0\n"
      "}\n"
      "ruin costs() {\n"
      "    for c in customers() {\n"
      "        let d = far(c)\n"
      "    }\n"
      "    let outside = far(random_customer())\n"
      "}\n",
      &errors);
  ASSERT_TRUE(program) << errors;
  const Helper& far = program->program.helpers[0];
  // The helper's loop: its set-up (statement, argument) in the body's cost,
  // its iterations (back edge, the call statement, select, n) charged by itself.
  EXPECT_EQ(firstLoop(far.body).fuelCost, 1 + 3);
  // The set-up, then `return dist(c, depot()) + 1.0`: the statement, '+', dist, c, depot(), 1.0.
  EXPECT_EQ(far.fuelCost, 2 + (1 + 1 + builtinFuelCost(BuiltinId::Dist) + 3));
  EXPECT_TRUE(far.spendsFuel);
  // The caller's loop: back edge, the let, the call (1 + the helper's body) and its argument.
  EXPECT_EQ(firstLoop(program->program.body).fuelCost, 1 + 1 + (1 + far.fuelCost) + 1);
}

std::vector<loader::Backend> backends() {
  std::vector<loader::Backend> all{loader::Backend::Interpreter};
  if (loader::jitAvailable()) all.push_back(loader::Backend::Jit);
  return all;
}

TEST(FuelCostTest, BothBackEndsChargeAndFaultAlike) {
  static const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  const std::string body = "    let x = 0.5\n    for k in range(0, 1000) { x = exp(-x) }\n";
  const auto program = compileText("ruin fuel_probe() {\n" + body + "}\n");
  ASSERT_TRUE(program);
  const std::int64_t perIteration = firstLoop(program->program.body).fuelCost;
  for (const auto backend : backends()) {
    const RunRecord enough = runOn(program, backend, state, 10, 1, 1000 * perIteration);
    EXPECT_EQ(enough.status, RuntimeStatus::Ok);
    EXPECT_EQ(enough.fuelUsed, 1000 * perIteration);
    // One unit short: the last iteration's back edge finds the fuel gone.
    const RunRecord shortOfOne = runOn(program, backend, state, 10, 1, 1000 * perIteration - 1);
    EXPECT_EQ(shortOfOne.status, RuntimeStatus::FuelExhausted);
    EXPECT_EQ(shortOfOne.fuelUsed, 1000 * perIteration - 1) << "out of fuel leaves none";
  }
}

// A counted loop whose body calls a helper with a loop is charged at each back
// edge, not in bulk: the helper's loop may run the fuel out mid-way.
TEST(FuelCostTest, BothBackEndsRunOutOfFuelAlikeInAHelperCalledInALoop) {
  static const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  const auto program = compileText(
      "fn spin(n: int) -> int {\n"
      "    let t = 0\n"
      "    for i in range(0, n) {\n"
      "        t += i\n"
      "    }\n"
      "    return t\n"
      "}\n"
      "ruin burn() {\n"
      "    let s = 0\n"
      "    for k in range(0, 100) {\n"
      "        s += spin(k)\n"
      "    }\n"
      "}\n");
  ASSERT_TRUE(program);
  for (const std::int64_t fuel : {100, 1000, 1001, 5000, 100000}) {
    const RunRecord reference = runOn(program, loader::Backend::Interpreter, state, 10, 1, fuel);
    EXPECT_EQ(reference.status, fuel < 100000 ? RuntimeStatus::FuelExhausted : RuntimeStatus::Ok);
    for (const auto backend : backends()) EXPECT_EQ(runOn(program, backend, state, 10, 1, fuel), reference) << fuel;
  }
}

TEST(FuelCostTest, CodeOutsideLoopsIsNotCharged) {
  static const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  const auto program =
      compileText("ruin straight() {\n    select(random_customer())\n    select(random_customer())\n}\n");
  ASSERT_TRUE(program);
  for (const auto backend : backends()) EXPECT_EQ(runOn(program, backend, state, 10, 1, 5).fuelUsed, 0);
}

}  // namespace
}  // namespace ails::test

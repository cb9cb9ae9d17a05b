// The interpreter (the reference) and the JIT agree on generated programs
// over random solution states: status, fault site, fuel used, selection and
// the random stream's position.

#include "jit/CompileTier.h"
#include "tests/dsl/DslTestSupport.h"
#include "tests/dsl/ProgramGenerator.h"

#include <gtest/gtest.h>

#include <deque>
#include <map>

namespace ails::test {
namespace {

using namespace dsl;

// The program with straight-line statements ahead of its ruin block's body (after the helpers): past the
// optimised tier's size, so that the JIT compiles it with the fast tier
// (compact lowering, FastISel). Code outside loops costs no fuel.
std::string padded(const std::string& source) {
  std::string padding;
  for (int i = 0; i < 150; ++i)
    padding += "\n    let pad_" + std::to_string(i) + " = " + std::to_string(i) + " * 3 + 1";
  const std::size_t header = source.rfind("ruin ", 0) == 0 ? 0 : source.find("\nruin ") + 1;
  return std::string(source).insert(source.find('{', header) + 1, padding);
}

void expectAgreement(int programs, bool fastTier) {
  std::deque<solver::StartingState> states;
  states.emplace_back(readInstance("X-n101-k25.vrp"), 1, true);
  states.emplace_back(readInstance("X-n148-k46.vrp"), 2, false);
  states.emplace_back(withoutDenseMatrix(readInstance("X-n101-k25.vrp")), 3, true);
  std::map<RuntimeStatus, int> outcomes;
  long long selected = 0;
  for (std::uint64_t seed = 0; seed < static_cast<std::uint64_t>(programs); ++seed) {
    const std::string source = fastTier ? padded(generateProgram(seed)) : generateProgram(seed);
    std::string errors;
    const auto program = compileText(source, &errors);
    ASSERT_TRUE(program) << errors << source;
    if (fastTier) {
      ASSERT_EQ(jit::planCompile(program->program).tier, jit::CompileTier::Fast) << source;
    }
    for (int run = 0; run < 6; ++run) {
      const solver::StartingState& state = states[(seed + run) % states.size()];
      const int omega = 1 + static_cast<int>((seed * 7 + run * 13) % 60);
      const std::uint64_t randomSeed = seed * 100 + run;
      const std::int64_t fuel = run % 2 ? 20'000 : 300;
      const std::vector<ParamValue> params = {ParamValue::ofFloat(run * 0.75), ParamValue::ofInt(run - 2)};
      const RunRecord reference = runOn(program, loader::Backend::Interpreter, state, omega, randomSeed, fuel, params);
      const RunRecord jit = runOn(program, loader::Backend::Jit, state, omega, randomSeed, fuel, params);
      ASSERT_EQ(reference, jit) << "program " << seed << " run " << run << "\ninterpreter: " << describe(reference)
                                << "\njit:         " << describe(jit) << "\n"
                                << source;
      ++outcomes[reference.status];
      selected += static_cast<long long>(reference.selection.size());
    }
  }
  // The comparison means something only if the programs do varied things.
  EXPECT_GT(outcomes[RuntimeStatus::Ok], programs / 4);
  EXPECT_GE(outcomes.size(), 5u) << "too few distinct fault kinds";
  EXPECT_GT(selected, programs * 6 * 5);
}

// Each built-in that charges its work, or reads state the generator rarely
// reaches (the fallback scan of random_unselected), over a sweep of fuel
// budgets that ends some runs inside the charged call and some at a back edge.
TEST(DifferentialTest, InterpreterAndJitAgreeOnTheWorkSizedBuiltins) {
  const std::vector<std::string> programs = {
      "ruin a() {\n    while count() < omega { select(random_unselected()) }\n"
      "    let c = random_unselected()\n    if is_depot(c) { select(customer(1)) }\n}\n",
      "ruin b() {\n    let m = array(0.0)\n    let r = route_array(0)\n"
      "    for i in range(0, 40) {\n        fill(m, float(i))\n        fill(r, i)\n"
      "        let c = random_customer()\n        r[route_of(c)] += position(c)\n"
      "        if m[c] + float(r[route_of(c)]) > 30.0 { select(c) }\n    }\n}\n",
      "ruin c() {\n    for c in customers() {\n        let r = route_of(c)\n"
      "        let d = abs(x(c) - route_centroid_x(r)) + abs(y(c) - route_centroid_y(r))\n"
      "        offer(c, d * sin(pi() * float(position(c)) / 7.0) + cos(d) - tan(0.1 * d))\n    }\n"
      "    select_best(omega)\n}\n",
      "ruin d() {\n    for i in range(0, 3 * omega) {\n        let c = random_unselected()\n"
      "        if position(c) % 2 == 0 { select(c) }\n    }\n}\n",
  };
  std::deque<solver::StartingState> states;
  states.emplace_back(readInstance("X-n101-k25.vrp"), 1, true);
  states.emplace_back(readInstance("X-n148-k46.vrp"), 2, false);
  std::map<RuntimeStatus, int> outcomes;
  for (std::size_t p = 0; p < programs.size(); ++p) {
    for (const bool fast : {false, true}) {
      const std::string source = fast ? padded(programs[p]) : programs[p];
      std::string errors;
      const auto program = compileText(source, &errors);
      ASSERT_TRUE(program) << errors << source;
      for (const auto& state : states) {
        for (const int omega : {5, 40, 100}) {
          for (const std::int64_t fuel : {1, 20, 60, 150, 400, 2'000, 100'000}) {
            const RunRecord reference = runOn(program, loader::Backend::Interpreter, state, omega, p + 7, fuel);
            const RunRecord jit = runOn(program, loader::Backend::Jit, state, omega, p + 7, fuel);
            ASSERT_EQ(reference, jit) << "omega " << omega << " fuel " << fuel
                                      << "\ninterpreter: " << describe(reference) << "\njit:         " << describe(jit)
                                      << "\n"
                                      << source;
            ++outcomes[reference.status];
          }
        }
      }
    }
  }
  EXPECT_GT(outcomes[RuntimeStatus::Ok], 0);
  EXPECT_GT(outcomes[RuntimeStatus::FuelExhausted], 0);
}

TEST(DifferentialTest, InterpreterAndJitAgreeOnGeneratedPrograms) { expectAgreement(250, false); }

TEST(DifferentialTest, InterpreterAndTheFastTierAgreeOnGeneratedPrograms) { expectAgreement(100, true); }

}  // namespace
}  // namespace ails::test

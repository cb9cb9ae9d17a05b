// heuristics/concentric.rh and sequential.rh select exactly what the C++
// built-ins select from the same random stream, on both back ends.

#include "solver/BuiltinRuins.h"
#include "solver/RuinHost.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

#include <deque>

namespace ails::test {
namespace {

using namespace dsl;

void expectSameAsBuiltin(const std::string& name, loader::Backend backend) {
  const auto program = loader::loadProgram(std::string(AILS_SOURCE_DIR) + "/heuristics/" + name + ".rh");
  auto builtin = solver::makeBuiltinRuin(name);
  std::deque<solver::StartingState> states;
  states.emplace_back(readInstance("X-n101-k25.vrp"), 1, true);
  states.emplace_back(readInstance("X-n101-k25.vrp"), 2, false);
  states.emplace_back(readInstance("X-n148-k46.vrp"), 3, true);
  int compared = 0;
  for (const auto& state : states) {
    const int n = state.instance.numCustomers();
    for (const int omega : {1, 2, 7, 15, 30, 60, n}) {
      for (std::uint64_t seed = 1; seed <= 15; ++seed) {
        solver::Random random(seed);
        solver::SelectionBuffer expected;
        builtin->select(state.view(), omega, random, expected);
        const RunRecord got = runOn(program, backend, state, omega, seed, kDefaultFuel);
        ASSERT_EQ(got.status, RuntimeStatus::Ok);
        ASSERT_EQ(got.selection, expected.toVector()) << name << " omega " << omega << " seed " << seed;
        ASSERT_EQ(got.randomAfter, random.next()) << "the random streams diverged";
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 3 * 7 * 15);
}

TEST(BuiltinEquivalenceTest, ConcentricInterpreter) { expectSameAsBuiltin("concentric", loader::Backend::Interpreter); }
TEST(BuiltinEquivalenceTest, SequentialInterpreter) { expectSameAsBuiltin("sequential", loader::Backend::Interpreter); }
#ifdef AILS_HAVE_JIT
TEST(BuiltinEquivalenceTest, ConcentricJit) { expectSameAsBuiltin("concentric", loader::Backend::Jit); }
TEST(BuiltinEquivalenceTest, SequentialJit) { expectSameAsBuiltin("sequential", loader::Backend::Jit); }
#endif

}  // namespace
}  // namespace ails::test

// Compile time bounded whatever the program: the tier chosen from the
// program's size, the interpreter for programs too large to compile, and the
// compile deadline's fallback to the interpreter.

#include "jit/CompileTier.h"
#include "jit/Jit.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

std::string repeated(const std::string& line, int times) {
  std::string body;
  for (int i = 0; i < times; ++i) body += "    " + line + "\n";
  return "ruin big() {\n    let b = false\n" + body + "}\n";
}

std::shared_ptr<const dsl::CheckedProgram> checked(const std::string& source) {
  std::string errors;
  auto program = compileText(source, &errors);
  if (!program) throw std::logic_error(errors);
  return program;
}

TEST(CompileTierTest, TheTierFollowsTheProgramsSize) {
  const auto small = jit::planCompile(checked(repeated("b = select(random_customer())", 100))->program);
  EXPECT_EQ(small.nodes, 2 + 100 * 3) << "the let and its literal, three nodes per line";
  EXPECT_EQ(small.tier, jit::CompileTier::Optimised);
  EXPECT_EQ(jit::planCompile(checked(repeated("b = select(random_customer())", 200))->program).tier,
            jit::CompileTier::Fast);
  EXPECT_EQ(jit::planCompile(checked(repeated("b = select(random_customer())", 2000))->program).tier,
            jit::CompileTier::Interpreted);
  const auto loops = jit::planCompile(checked(repeated("for i in range(0, 2) { b = true }", 70))->program);
  EXPECT_EQ(loops.loops, 70);
  EXPECT_LE(loops.nodes, jit::kMaxOptimisedNodes);
  EXPECT_EQ(loops.tier, jit::CompileTier::Fast) << "beyond the loop bound";
  std::string nested = "ruin deep() {\n";
  for (int d = 0; d < 30; ++d) nested += "for i" + std::to_string(d) + " in range(0, 2) {\n";
  nested += std::string(30, '}') + "\n}\n";
  const auto deep = jit::planCompile(checked(nested)->program);
  EXPECT_EQ(deep.loopDepth, 30);
  EXPECT_EQ(deep.tier, jit::CompileTier::Optimised) << "nesting costs little without loop passes";
}

// A helper is compiled in place of each call: its nodes, loops and loop
// depth count at every call, inside the loops around the call.
TEST(CompileTierTest, AHelpersNodesCountAtEachCall) {
  const std::string helper =
      "fn spin(n: int) -> int {\n"
      "    for i in range(0, n) {\n"
      "        select(random_customer())\n"
      "    }\n"
      "    return n\n"
      "}\n";
  const auto once = jit::planCompile(checked(helper + "ruin r() {\n    let a = spin(1)\n}\n")->program);
  const auto thrice = jit::planCompile(
      checked(helper +
              "ruin r() {\n    for k in range(0, 3) {\n        let a = spin(1) + spin(2) + spin(3)\n    }\n}\n")
          ->program);
  // The helper's body: the loop (3: statement, two arguments), its call
  // statement (3), the return and its variable (2).
  EXPECT_EQ(once.nodes, 2 + 1 + 8);
  EXPECT_EQ(once.loops, 1);
  EXPECT_EQ(thrice.loops, 1 + 3);
  EXPECT_EQ(thrice.loopDepth, 2);
  EXPECT_EQ(thrice.nodes, 3 + 1 + 2 + 3 * (2 + 8));
}

TEST(CompileTierTest, AProgramTooLargeToCompileRunsInTheInterpreterWithTheSameResults) {
  static const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  const auto program = checked(repeated("b = select(random_customer())", 2000));
  const auto before = jit::jitCacheStats();
  const auto code = jit::compileWithJit(program);
  EXPECT_EQ(code->nativeEntry(), nullptr);
  EXPECT_EQ(jit::jitCacheStats().interpreted, before.interpreted + 1);
  EXPECT_EQ(jit::jitCacheStats().compilations, before.compilations);
  EXPECT_EQ(runOn(program, loader::Backend::Jit, state, 10, 4, 1000),
            runOn(program, loader::Backend::Interpreter, state, 10, 4, 1000));
}

TEST(CompileTierTest, ACompileLateForItsDeadlineFallsBackToTheInterpreter) {
  // A distinct program, so that the cache cannot answer at once.
  const auto program = checked(repeated("b = select(random_customer())", 300) + "# deadline test\n");
  const auto before = jit::jitCacheStats();
  const auto late = jit::compileWithJit(program, std::chrono::milliseconds(0));
  EXPECT_EQ(late->nativeEntry(), nullptr);
  EXPECT_EQ(jit::jitCacheStats().deadlineMisses, before.deadlineMisses + 1);
  // The engine is still sound: with time to finish, the same program gets native code.
  const auto onTime = jit::compileWithJit(program);
  EXPECT_NE(onTime->nativeEntry(), nullptr);
}

}  // namespace
}  // namespace ails::test

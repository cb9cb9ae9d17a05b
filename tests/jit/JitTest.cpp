// The JIT's sandbox and memory: only the runtime ABI links, compiled code is
// shared by canonical source and freed when dropped.

#include "jit/Jit.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

#include <sstream>

namespace ails::test {
namespace {

using namespace dsl;

const char* callOutside(const char* symbol) {
  static std::string ir;
  ir = std::string("declare i32 @") + symbol +
       "(ptr)\n"
       "define void @escape(ptr %ctx) {\n"
       "  %r = call i32 @" +
       symbol +
       "(ptr %ctx)\n"
       "  ret void\n"
       "}\n";
  return ir.c_str();
}

TEST(JitTest, CodeCanReachOnlyTheRuntimeAbi) {
  for (const char* symbol : {"puts", "system", "abort", "exit", "malloc", "dlopen"}) {
    const std::string error = jit::linkInSandbox(callOutside(symbol), "escape");
    EXPECT_NE(error.find(symbol), std::string::npos) << symbol << " linked: " << error;
  }
  const std::string ok =
      "declare i64 @ails_rh_random_int(ptr, i64, i64, i32)\n"
      "define void @allowed(ptr %ctx) {\n"
      "  %r = call i64 @ails_rh_random_int(ptr %ctx, i64 1, i64 2, i32 0)\n"
      "  ret void\n"
      "}\n";
  EXPECT_EQ(jit::linkInSandbox(ok, "allowed"), "");
}

TEST(JitTest, IdenticalHeuristicsShareCodeAndDroppedCodeIsFreed) {
  const std::string source = "ruin a() {\n  select(random_customer())\n}\n";
  const std::string sameCanonically = "# a comment\nruin a() { select(random_customer()); }";
  const auto before = jit::jitCacheStats();
  {
    auto first = jit::compileWithJit(compileText(source));
    auto second = jit::compileWithJit(compileText(sameCanonically));
    const auto during = jit::jitCacheStats();
    EXPECT_EQ(during.compilations, before.compilations + 1);
    EXPECT_EQ(during.hits, before.hits + 1);
    EXPECT_EQ(during.live, before.live + 1);
  }
  EXPECT_EQ(jit::jitCacheStats().live, before.live);
  // Compiling again after the drop is a fresh compilation that works.
  const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  const RunRecord r = runOn(compileText(source), loader::Backend::Jit, state, 1, 1, 100);
  EXPECT_EQ(r.selection.size(), 1u);
  EXPECT_EQ(jit::jitCacheStats().compilations, before.compilations + 2);
}

TEST(JitTest, OptimisedIrHasTheHotQueriesInline) {
  const auto program = loader::loadProgram(std::string(AILS_SOURCE_DIR) + "/heuristics/concentric.rh");
  const std::string ir = jit::optimisedIr(*program);
  EXPECT_NE(ir.find("define { i64, i64 } @heuristic.concentric("), std::string::npos);
  // The random draw, the neighbour walk and select() are loads and stores:
  // the whole heuristic calls nothing but LLVM intrinsics (rotates).
  std::istringstream lines(ir);
  for (std::string line; std::getline(lines, line);)
    if (line.find("call ") != std::string::npos) {
      EXPECT_NE(line.find("@llvm."), std::string::npos) << line;
    }
  EXPECT_NE(ir.find(" i128 "), std::string::npos) << "the inline multiply-shift draw";
}

TEST(JitTest, AHeuristicNamedAfterARuntimeFunctionDoesNotCallItself) {
  const auto program = compileText("ruin exp() {\n    let x = exp(random_float())\n    select(customer(int(x)))\n}\n");
  ASSERT_TRUE(program);
  const std::string ir = jit::optimisedIr(*program);
  const std::string definition = "define { i64, i64 } @heuristic.exp(";
  const auto defined = ir.find(definition);
  ASSERT_NE(defined, std::string::npos) << ir;
  EXPECT_NE(ir.find("call double @ails_rh_exp("), std::string::npos) << ir;
  EXPECT_EQ(ir.find("@heuristic.exp(", defined + definition.size()), std::string::npos) << "a self-call:\n" << ir;
}

}  // namespace
}  // namespace ails::test

// The JIT's sandbox and memory: only the runtime ABI links, compiled code is
// shared by canonical source and freed when dropped.

#include "jit/Jit.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

namespace ails::dsl::testing {
namespace {

const char* callOutside(const char* symbol) {
  static std::string ir;
  ir = std::string("declare i32 @") + symbol + "(ptr)\n"
       "define void @escape(ptr %ctx) {\n"
       "  %r = call i32 @" + symbol + "(ptr %ctx)\n"
       "  ret void\n"
       "}\n";
  return ir.c_str();
}

TEST(JitTest, CodeCanReachOnlyTheRuntimeAbi) {
  for (const char* symbol : {"puts", "system", "abort", "exit", "malloc", "dlopen"}) {
    const std::string error = jit::linkInSandbox(callOutside(symbol), "escape");
    EXPECT_NE(error.find(symbol), std::string::npos) << symbol << " linked: " << error;
  }
  const std::string ok = "declare double @ails_rh_random_float(ptr)\n"
                         "define void @allowed(ptr %ctx) {\n"
                         "  %r = call double @ails_rh_random_float(ptr %ctx)\n"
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
  const SolutionState state(readInstance("X-n101-k25.vrp"), 1, true);
  const RunRecord r = runOn(compileText(source), app::Backend::Jit, state, 1, 1, 100);
  EXPECT_EQ(r.selection.size(), 1u);
  EXPECT_EQ(jit::jitCacheStats().compilations, before.compilations + 2);
}

TEST(JitTest, OptimisedIrHasTheHotQueriesInline) {
  const auto program = app::loadProgram(std::string(AILS_SOURCE_DIR) + "/heuristics/concentric.rh");
  const std::string ir = jit::optimisedIr(*program);
  EXPECT_NE(ir.find("define void @ails_rh_concentric"), std::string::npos);
  // The neighbour walk and select() are loads and stores, not calls; only the
  // random stream is a call.
  EXPECT_NE(ir.find("call i64 @ails_rh_random_below"), std::string::npos);
  EXPECT_EQ(ir.find("call void @ails_rh_offer"), std::string::npos);
  std::size_t calls = 0;
  for (std::size_t at = ir.find(" call "); at != std::string::npos; at = ir.find(" call ", at + 1)) ++calls;
  EXPECT_EQ(calls, 1u) << ir;
}

}  // namespace
}  // namespace ails::dsl::testing

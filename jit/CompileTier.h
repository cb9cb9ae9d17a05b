#pragma once
// How much the JIT spends on a program, chosen from its syntax tree before
// anything is lowered, so that compile time stays bounded whatever the
// program. Small programs (every shipped and evolved heuristic) get the
// optimised tier's short pass list (TieredOptimiser.cpp) and full
// instruction selection. Its time still grows faster than the program (with
// the inline random draws above all: 400 nodes of `select(random_customer())`
// take about 0.2 s, 1,600 nodes 1.2 s, 3,200 nodes 4 s), so larger ones get
// mem2reg only, FastISel (CodeGenOpt::None) and random draws as runtime calls
// (LoweringStyle::Compact). Loops and their nesting no longer cost much
// without O2's loop passes (78 loops in 400 nodes: 73 ms; 63 nested: 40 ms),
// so only the loop count has a bound, a generous one. Programs too large for
// even the fast tier within the compile time limit run in the interpreter,
// which computes the same selections. Figures: jit/README.md and
// docs/RESULTS.md, "Fuel per unit of work, and the largest programs within
// the limits" (`limits_benchmark`).

#include "dsl/Ast.h"

namespace ails::jit {

enum class CompileTier { Optimised, Fast, Interpreted };

// The optimised tier: at most this many statements and expressions, and loops.
constexpr int kMaxOptimisedNodes = 400;
constexpr int kMaxOptimisedLoops = 64;
// The fast tier: at most this many statements and expressions.
constexpr int kMaxCompiledNodes = 5000;

// What the JIT measured of a program and the tier it chose.
struct CompilePlan {
  int nodes = 0;
  int loops = 0;
  int loopDepth = 0;
  CompileTier tier = CompileTier::Optimised;
};

CompilePlan planCompile(const dsl::Program& program);

const char* tierName(CompileTier tier);  // "optimised", "fast" or "interpreter"

}  // namespace ails::jit

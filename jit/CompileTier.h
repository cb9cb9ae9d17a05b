#pragma once
// How much the JIT spends on a program, chosen from its syntax tree before
// anything is lowered, so that compile time stays bounded whatever the
// program. Small programs (every shipped and evolved heuristic) get LLVM's O2
// pipeline and full instruction selection. O2's time grows faster than the
// program (with the number of loops above all), so larger ones get mem2reg
// only, FastISel (CodeGenOpt::None) and random draws as runtime calls
// (LoweringStyle::Compact). Programs too large for even that within the
// compile time limit run in the interpreter, which computes the same
// selections. Figures: docs/RESULTS.md, "Fuel per unit of work, and the largest programs
// within the limits" (`limits_benchmark`).

#include "dsl/Ast.h"

namespace ails::jit {

enum class CompileTier { Optimised, Fast, Interpreted };

// The optimised tier: at most this many statements and expressions, loops, and loops nested.
constexpr int kMaxOptimisedNodes = 400;
constexpr int kMaxOptimisedLoops = 16;
constexpr int kMaxOptimisedLoopDepth = 6;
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

const char* tierName(CompileTier tier);  // "O2", "fast" or "interpreter"

}  // namespace ails::jit

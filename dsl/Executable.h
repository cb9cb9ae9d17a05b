#pragma once
// A back end's runnable form of a checked program: the interpreter or JIT code.

#include "dsl/Runtime.h"
#include "solver/RuinHeuristic.h"

namespace ails::dsl {

// JIT code's entry (jit/Lowering.cpp). What changes per call comes in
// registers, so that a call stores next to nothing: the solution's arrays
// (`view`), omega, the random stream (its four state words, drawn inline) and
// the buffer the selection is written into. `ctx` holds what bind() set once
// (instance, stamps, arrays, fuelBudget) and the stamp; the code writes
// ctx->fuel, and ctx->status and ctx->site on a fault.
using NativeEntry = RhResult (*)(RhContext* ctx, const solver::SolutionView* view, std::int64_t omega,
                                 solver::Random* random, std::int32_t* selection);

class Executable {
 public:
  virtual ~Executable() = default;
  // Runs the heuristic once against `ctx`; faults end the run with ctx.status set.
  virtual void run(RhContext& ctx) = 0;
  // Machine code that run() calls, for callers that call it directly; null for the interpreter.
  virtual NativeEntry nativeEntry() const { return nullptr; }
};

}  // namespace ails::dsl

#pragma once
// A back end's runnable form of a checked program: the interpreter or JIT code.

#include "dsl/Runtime.h"

namespace ails::dsl {

using NativeEntry = void (*)(RhContext*);

class Executable {
 public:
  virtual ~Executable() = default;
  // Runs the heuristic once against `ctx`; faults end the run with ctx.status set.
  virtual void run(RhContext& ctx) = 0;
  // Machine code that run() calls, for callers that call it directly; null for the interpreter.
  virtual NativeEntry nativeEntry() const { return nullptr; }
};

}  // namespace ails::dsl

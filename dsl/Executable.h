#pragma once
// A back end's runnable form of a checked program: the interpreter or JIT code.

#include "dsl/Runtime.h"

namespace ails::dsl {

class Executable {
 public:
  virtual ~Executable() = default;
  // Runs the heuristic once against `ctx`; faults end the run with ctx.status set.
  virtual void run(RhContext& ctx) = 0;
};

}  // namespace ails::dsl

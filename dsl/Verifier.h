#pragma once
// The safety limits a checked program must meet before it may run: storage
// only as instance-sized arrays declared once at the top level of the ruin
// block, bounded program size, variable count and helpers. Loops need no rule here: every back edge
// is charged the work of an iteration by both back ends (FuelCost.h), and the
// size limit bounds the code outside loops.

#include "dsl/Ast.h"
#include "dsl/Diagnostics.h"

namespace ails::dsl {

constexpr int kMaxArrays = 8;
constexpr int kMaxSlots = 1024;
// Statements and expressions, each helper counted once as written and once
// more at every call (both back ends run its body in place of the call).
constexpr int kMaxNodes = 20000;
constexpr int kMaxHelpers = 32;
constexpr int kMaxHelperParams = 8;
// Helper calls inside one another: a helper that calls a helper that ... (the
// ruin block's own call not counted).
constexpr int kMaxHelperDepth = 8;

bool verify(const Program& program, Diagnostics& diagnostics);

}  // namespace ails::dsl

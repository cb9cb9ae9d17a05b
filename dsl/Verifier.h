#pragma once
// The safety limits a checked program must meet before it may run: storage
// only as instance-sized arrays declared once at the top level, bounded
// program size and variable count. Loops need no rule here: every back edge
// is charged the work of an iteration by both back ends (FuelCost.h), and the
// size limit bounds the code outside loops.

#include "dsl/Ast.h"
#include "dsl/Diagnostics.h"

namespace ails::dsl {

constexpr int kMaxArrays = 8;
constexpr int kMaxSlots = 1024;
constexpr int kMaxNodes = 20000;

bool verify(const Program& program, Diagnostics& diagnostics);

}  // namespace ails::dsl

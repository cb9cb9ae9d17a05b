#pragma once
// Fuel that measures work. Every loop iteration is charged, at its back edge,
// the cost of one pass through the loop: the statements and expressions of its
// body (built-in calls weighted by what they cost), the condition of a while,
// and the set-up of the loops nested in it (their own iterations are charged
// by them). The cost of a pass is the same whichever branches it takes, an
// upper bound, so that both back ends charge identical amounts at identical
// points and a fault leaves the same fuel in each. Code outside every loop runs
// once per call and is bounded by the program size limit (Verifier.h), so it
// is not charged. The built-ins whose work grows with the instance (fill,
// random_unselected's fallback scan, the first route centroid of a call) also
// charge that work where they do it, in the runtime function both back ends
// call (dsl/Runtime.cpp): the same amount at the same point in each. A helper call costs its arguments plus the
// helper's body run once (its own loops charge their iterations), so that a helper called in a loop is paid for by that
// loop.

#include "dsl/Ast.h"

#include <cstdint>
#include <vector>

namespace ails::dsl {

// What one call of a built-in costs, in fuel units (1 is a plain operation).
std::int64_t builtinFuelCost(BuiltinId id);
// Whether a call of the built-in may also charge work that depends on the instance (above).
bool chargesWork(BuiltinId id);

// Sets Stmt::fuelCost of every loop in the program, and each helper's
// fuelCost and spendsFuel.
void assignFuelCosts(Program& program);

// Whether running `statements` may charge fuel: a loop in them, a built-in
// that charges its work, or a call of a helper that does either (set by
// assignFuelCosts, so only after it).
bool spendsFuel(const Block& statements, const std::vector<Helper>& helpers);

}  // namespace ails::dsl

#pragma once
// Recursive-descent parser for grammar/rh.ebnf. Nesting is bounded (kMaxDepth)
// so that no input can exhaust the stack; after an error it resynchronises at
// the next statement so that one run reports every syntax error.

#include "dsl/Ast.h"
#include "dsl/Diagnostics.h"

#include <optional>

namespace ails::dsl {

constexpr int kMaxDepth = 64;

// The program, or nothing when there were syntax errors (all in `diagnostics`).
std::optional<Program> parse(const SourceFile& file, Diagnostics& diagnostics);

}  // namespace ails::dsl

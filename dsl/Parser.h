#pragma once
// Recursive-descent parser for grammar/rh.ebnf. Nesting is bounded (the
// limits below, each in the unit its E202 message names) so that no input can
// exhaust the stack of any pass; after an error it resynchronises at the next
// statement so that one run reports every syntax error.

#include "dsl/Ast.h"
#include "dsl/Diagnostics.h"

#include <optional>

namespace ails::dsl {

// Blocks inside one another within the heuristic's body. The branches of an
// if / else-if chain are side by side: an `else if` nests nothing.
constexpr int kMaxBlockDepth = 64;
// `else if` branches and blocks around any statement: what the passes recurse
// along, since the tree holds each `else if` inside the branch before it.
constexpr int kMaxStatementDepth = 1000;
// Parentheses, index brackets and argument lists inside one another.
constexpr int kMaxBracketDepth = 64;
// Operations inside one another in an expression (in a + b + c the first '+'
// is inside the second): the height of its tree.
constexpr int kMaxExpressionHeight = 256;

// The program, or nothing when there were syntax errors (all in `diagnostics`).
std::optional<Program> parse(const SourceFile& file, Diagnostics& diagnostics);

}  // namespace ails::dsl

#pragma once
// The canonical text of a parsed program: one statement per line, four-space
// indents, minimal parentheses, comments dropped, numbers in a fixed form.
// Two sources with the same canonical text are the same heuristic (the JIT
// cache and the evolution loop's duplicate check key on it).

#include "dsl/Ast.h"

#include <string>

namespace ails::dsl {

std::string format(const Program& program);
// The canonical text as if the program were called `name`.
std::string format(const Program& program, const std::string& name);

}  // namespace ails::dsl

#pragma once
// Name resolution and type checking of a parsed program (see Ast.h for what
// it records in the tree). Reports every error it finds; a program that passes
// is fully typed, and every value of type customer or route it can compute is
// a valid node or route, so that the back ends index the solver's arrays with
// them unchecked.

#include "dsl/Ast.h"
#include "dsl/Diagnostics.h"

namespace ails::dsl {

// True when the program is well typed. With `file`, messages that name a
// second place (where a helper is defined) give its line:col.
bool check(Program& program, Diagnostics& diagnostics, const SourceFile* file = nullptr);

}  // namespace ails::dsl

#pragma once
// Splits a .rh source into tokens. Rejects invalid UTF-8, characters outside
// the language, and literals that do not fit, all with their location; the
// token stream always ends with End so that the parser can go on after errors.

#include "dsl/Diagnostics.h"
#include "dsl/Token.h"

#include <vector>

namespace ails::dsl {

std::vector<Token> lex(const SourceFile& file, Diagnostics& diagnostics);

}  // namespace ails::dsl

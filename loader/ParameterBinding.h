#pragma once
// Values for a program's declared parameters: the defaults, overridden by
// "name=value" settings from a command line or a `--ruin` value.

#include "dsl/Ast.h"

#include <string>
#include <vector>

namespace ails::loader {

// One value per declared parameter, in declaration order. A value is written
// as a default is in a program ("-"? NUMBER, dsl/ParamLiteral.h) and read
// exactly. Throws solver::InputError naming `context` and the problem: a
// setting that is not name=value, an unknown name, a value that is not such a
// number, an int that is not a whole number or is outside the int64 range.
std::vector<dsl::ParamValue> bindParameters(const dsl::Program& program, const std::vector<std::string>& assignments,
                                            const std::string& context);

}  // namespace ails::loader

#pragma once
// A parameter's value from the way it is written, "-"? NUMBER: a default in a
// program and a `name=value` setting (`--param`, `--ruin en.rh:step=3`) are
// read by the same rules, exactly. An int takes an integer literal in the
// int64 range and is never rounded; a float takes any number (an integer
// literal becomes the nearest double, as everywhere in the language).

#include "dsl/ParamValue.h"
#include "dsl/Token.h"
#include "dsl/Types.h"

#include <optional>
#include <string>
#include <string_view>

namespace ails::dsl {

// The value of `number` (an Int or Float token), negated when `negative`, for
// a parameter of `type`; nothing, with the reason in `problem`, when it does
// not fit the type.
std::optional<ParamValue> paramValueOf(Type type, bool negative, const Token& number, std::string& problem);

// The same from text that is exactly "-"? NUMBER, with nothing around it.
std::optional<ParamValue> parseParamValue(std::string_view text, Type type, std::string& problem);

}  // namespace ails::dsl

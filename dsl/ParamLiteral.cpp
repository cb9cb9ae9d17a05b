#include "dsl/ParamLiteral.h"

#include "dsl/Lexer.h"

#include <limits>

namespace ails::dsl {

std::optional<ParamValue> paramValueOf(Type type, bool negative, const Token& number, std::string& problem) {
  // The lexer gives an integer literal's magnitude, at most 2^63, wrapped into intValue.
  const auto magnitude = static_cast<std::uint64_t>(number.intValue);
  if (type == Type::Float) {
    const double v = number.kind == TokenKind::Int ? static_cast<double>(magnitude) : number.floatValue;
    return ParamValue::ofFloat(negative ? -v : v);
  }
  if (number.kind != TokenKind::Int) {
    problem = "not a whole number; an int is written like 3 or -3";
    return std::nullopt;
  }
  if (!negative && magnitude > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    problem = "outside the int range -9223372036854775808..9223372036854775807";
    return std::nullopt;
  }
  return ParamValue::ofInt(static_cast<std::int64_t>(negative ? 0 - magnitude : magnitude));
}

std::optional<ParamValue> parseParamValue(std::string_view text, Type type, std::string& problem) {
  Diagnostics diagnostics;
  const std::vector<Token> tokens = lex(SourceFile("value", std::string(text)), diagnostics);
  if (!diagnostics.empty()) {
    problem = "not a number: " + diagnostics.list().front().message;
    return std::nullopt;
  }
  const bool negative = tokens.size() == 3 && tokens[0].kind == TokenKind::Minus;
  const Token& number = tokens[negative ? 1 : 0];
  const bool bare = tokens.size() == (negative ? 3u : 2u) && number.range.begin == (negative ? 1u : 0u) &&
                    number.range.end == text.size();
  if (!bare || (number.kind != TokenKind::Int && number.kind != TokenKind::Float)) {
    problem = "not a number (write it as in a program: 3, -2.5, 1e-3)";
    return std::nullopt;
  }
  return paramValueOf(type, negative, number, problem);
}

}  // namespace ails::dsl

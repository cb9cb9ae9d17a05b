#pragma once
// The tokens of the .rh language.

#include "dsl/Source.h"

#include <cstdint>
#include <string>

namespace ails::dsl {

enum class TokenKind {
  End,
  Ident,
  Int,
  Float,
  // keywords
  Ruin,
  Fn,
  Let,
  If,
  Else,
  While,
  For,
  In,
  Break,
  Continue,
  Return,
  And,
  Or,
  Not,
  True,
  False,
  // punctuation
  LParen,
  RParen,
  LBrace,
  RBrace,
  LBracket,
  RBracket,
  Comma,
  Colon,
  Arrow,
  Semicolon,
  Plus,
  Minus,
  Star,
  Slash,
  Percent,
  Assign,
  PlusAssign,
  MinusAssign,
  StarAssign,
  SlashAssign,
  Equal,
  NotEqual,
  Less,
  LessEqual,
  Greater,
  GreaterEqual,
};

struct Token {
  TokenKind kind = TokenKind::End;
  SourceRange range;
  std::string text;             // identifiers
  bool afterLineBreak = false;  // a line ends between the previous token and this one
  std::int64_t intValue = 0;
  double floatValue = 0.0;
};

// How a token kind is written, for "expected ..." messages.
const char* spelling(TokenKind kind);

}  // namespace ails::dsl

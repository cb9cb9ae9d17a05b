#include "dsl/Lexer.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string_view>
#include <unordered_map>

namespace ails::dsl {

const char* spelling(TokenKind kind) {
  switch (kind) {
    case TokenKind::End: return "end of file";
    case TokenKind::Ident: return "a name";
    case TokenKind::Int: return "an integer";
    case TokenKind::Float: return "a number";
    case TokenKind::Ruin: return "'ruin'";
    case TokenKind::Fn: return "'fn'";
    case TokenKind::Let: return "'let'";
    case TokenKind::If: return "'if'";
    case TokenKind::Else: return "'else'";
    case TokenKind::While: return "'while'";
    case TokenKind::For: return "'for'";
    case TokenKind::In: return "'in'";
    case TokenKind::Break: return "'break'";
    case TokenKind::Continue: return "'continue'";
    case TokenKind::Return: return "'return'";
    case TokenKind::And: return "'and'";
    case TokenKind::Or: return "'or'";
    case TokenKind::Not: return "'not'";
    case TokenKind::True: return "'true'";
    case TokenKind::False: return "'false'";
    case TokenKind::LParen: return "'('";
    case TokenKind::RParen: return "')'";
    case TokenKind::LBrace: return "'{'";
    case TokenKind::RBrace: return "'}'";
    case TokenKind::LBracket: return "'['";
    case TokenKind::RBracket: return "']'";
    case TokenKind::Comma: return "','";
    case TokenKind::Colon: return "':'";
    case TokenKind::Arrow: return "'->'";
    case TokenKind::Semicolon: return "';'";
    case TokenKind::Plus: return "'+'";
    case TokenKind::Minus: return "'-'";
    case TokenKind::Star: return "'*'";
    case TokenKind::Slash: return "'/'";
    case TokenKind::Percent: return "'%'";
    case TokenKind::Assign: return "'='";
    case TokenKind::PlusAssign: return "'+='";
    case TokenKind::MinusAssign: return "'-='";
    case TokenKind::StarAssign: return "'*='";
    case TokenKind::SlashAssign: return "'/='";
    case TokenKind::Equal: return "'=='";
    case TokenKind::NotEqual: return "'!='";
    case TokenKind::Less: return "'<'";
    case TokenKind::LessEqual: return "'<='";
    case TokenKind::Greater: return "'>'";
    case TokenKind::GreaterEqual: return "'>='";
  }
  return "?";
}

namespace {

const std::unordered_map<std::string_view, TokenKind> kKeywords = {
    {"ruin", TokenKind::Ruin},     {"fn", TokenKind::Fn},
    {"let", TokenKind::Let},       {"if", TokenKind::If},
    {"else", TokenKind::Else},     {"while", TokenKind::While},
    {"for", TokenKind::For},       {"in", TokenKind::In},
    {"break", TokenKind::Break},   {"continue", TokenKind::Continue},
    {"return", TokenKind::Return}, {"and", TokenKind::And},
    {"or", TokenKind::Or},         {"not", TokenKind::Not},
    {"true", TokenKind::True},     {"false", TokenKind::False},
};

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isIdentChar(char c) { return isIdentStart(c) || isDigit(c); }

// Length of the UTF-8 sequence starting at s[i], or 0 when it is invalid
// (overlong forms, surrogates and code points above U+10FFFF included).
std::size_t utf8Length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = b(0);
  if (c < 0x80) return 1;
  std::size_t n;
  std::uint32_t cp;
  if ((c & 0xE0) == 0xC0) {
    n = 2;
    cp = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    n = 3;
    cp = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    n = 4;
    cp = c & 0x07;
  } else
    return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b(k) & 0x3F);
  }
  const std::uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < least[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

class Lexer {
 public:
  Lexer(const SourceFile& file, Diagnostics& diagnostics) : src_(file.text()), diagnostics_(diagnostics) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    while (true) {
      const bool lineBreak = skipSpaceAndComments();
      if (pos_ >= src_.size()) break;
      Token t;
      t.afterLineBreak = lineBreak || tokens.empty();
      if (scan(t)) tokens.push_back(std::move(t));
    }
    Token end;
    end.afterLineBreak = true;
    end.range = {static_cast<std::uint32_t>(src_.size()), static_cast<std::uint32_t>(src_.size())};
    tokens.push_back(end);
    return tokens;
  }

 private:
  SourceRange rangeFrom(std::size_t begin) const {
    return {static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(pos_)};
  }

  // Whether a line ended on the way: LF, CR LF and a lone CR each end a line.
  bool skipSpaceAndComments() {
    bool lineBreak = false;
    while (pos_ < src_.size()) {
      const char c = src_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        lineBreak |= c != ' ' && c != '\t';
        ++pos_;
      } else if (c == '#' || (c == '/' && pos_ + 1 < src_.size() && src_[pos_ + 1] == '/')) {
        // Comments may hold any valid UTF-8 and run to the end of the line.
        while (pos_ < src_.size() && src_[pos_] != '\n' && src_[pos_] != '\r') {
          const std::size_t n = utf8Length(src_, pos_);
          if (n == 0) {
            diagnostics_.error("E102", {static_cast<std::uint32_t>(pos_), static_cast<std::uint32_t>(pos_ + 1)},
                               "invalid UTF-8 byte in a comment");
            ++pos_;
          } else {
            pos_ += n;
          }
        }
      } else {
        return lineBreak;
      }
    }
    return lineBreak;
  }

  bool scan(Token& t) {
    const std::size_t begin = pos_;
    const char c = src_[pos_];
    if (isIdentStart(c)) {
      while (pos_ < src_.size() && isIdentChar(src_[pos_])) ++pos_;
      t.range = rangeFrom(begin);
      t.text = src_.substr(begin, pos_ - begin);
      const auto keyword = kKeywords.find(t.text);
      t.kind = keyword == kKeywords.end() ? TokenKind::Ident : keyword->second;
      if (t.text.size() > 64) {
        diagnostics_.error("E105", t.range, "name longer than 64 characters");
      }
      return true;
    }
    if (isDigit(c)) return scanNumber(t);
    if (static_cast<unsigned char>(c) >= 0x80) {
      const std::size_t n = utf8Length(src_, pos_);
      pos_ += n == 0 ? 1 : n;
      if (n == 0)
        diagnostics_.error("E102", rangeFrom(begin), "invalid UTF-8 byte");
      else
        diagnostics_.error("E103", rangeFrom(begin), "non-ASCII character outside a comment");
      return false;
    }
    ++pos_;
    const auto next = [&](char want) {
      if (pos_ < src_.size() && src_[pos_] == want) {
        ++pos_;
        return true;
      }
      return false;
    };
    switch (c) {
      case '(': t.kind = TokenKind::LParen; break;
      case ')': t.kind = TokenKind::RParen; break;
      case '{': t.kind = TokenKind::LBrace; break;
      case '}': t.kind = TokenKind::RBrace; break;
      case '[': t.kind = TokenKind::LBracket; break;
      case ']': t.kind = TokenKind::RBracket; break;
      case ',': t.kind = TokenKind::Comma; break;
      case ':': t.kind = TokenKind::Colon; break;
      case ';': t.kind = TokenKind::Semicolon; break;
      case '%': t.kind = TokenKind::Percent; break;
      case '+': t.kind = next('=') ? TokenKind::PlusAssign : TokenKind::Plus; break;
      case '-': t.kind = next('=') ? TokenKind::MinusAssign : next('>') ? TokenKind::Arrow : TokenKind::Minus; break;
      case '*': t.kind = next('=') ? TokenKind::StarAssign : TokenKind::Star; break;
      case '/': t.kind = next('=') ? TokenKind::SlashAssign : TokenKind::Slash; break;
      case '=': t.kind = next('=') ? TokenKind::Equal : TokenKind::Assign; break;
      case '<': t.kind = next('=') ? TokenKind::LessEqual : TokenKind::Less; break;
      case '>': t.kind = next('=') ? TokenKind::GreaterEqual : TokenKind::Greater; break;
      case '!':
        if (next('=')) {
          t.kind = TokenKind::NotEqual;
          break;
        }
        diagnostics_.error("E103", rangeFrom(begin), "unexpected character '!' (write 'not' for negation)");
        return false;
      case '&':
      case '|':
        next(c);
        diagnostics_.error("E103", rangeFrom(begin),
                           std::string("unexpected '") + c + "' (write '" + (c == '&' ? "and" : "or") + "')");
        return false;
      default:
        diagnostics_.error("E103", rangeFrom(begin),
                           static_cast<unsigned char>(c) < 0x20 || c == 0x7f
                               ? "unexpected control character"
                               : std::string("unexpected character '") + c + "'");
        return false;
    }
    t.range = rangeFrom(begin);
    return true;
  }

  // NUMBER ::= DIGIT+ ( "." DIGIT+ )? ( [eE] [+-]? DIGIT+ )?
  bool scanNumber(Token& t) {
    const std::size_t begin = pos_;
    bool isFloat = false;
    while (pos_ < src_.size() && isDigit(src_[pos_])) ++pos_;
    if (pos_ + 1 < src_.size() && src_[pos_] == '.' && isDigit(src_[pos_ + 1])) {
      isFloat = true;
      ++pos_;
      while (pos_ < src_.size() && isDigit(src_[pos_])) ++pos_;
    }
    if (pos_ < src_.size() && (src_[pos_] == 'e' || src_[pos_] == 'E')) {
      std::size_t p = pos_ + 1;
      if (p < src_.size() && (src_[p] == '+' || src_[p] == '-')) ++p;
      if (p < src_.size() && isDigit(src_[p])) {
        isFloat = true;
        pos_ = p;
        while (pos_ < src_.size() && isDigit(src_[pos_])) ++pos_;
      }
    }
    t.range = rangeFrom(begin);
    const std::string text = src_.substr(begin, pos_ - begin);
    if (pos_ < src_.size() && isIdentChar(src_[pos_])) {
      while (pos_ < src_.size() && isIdentChar(src_[pos_])) ++pos_;
      diagnostics_.error("E104", rangeFrom(begin), "malformed number '" + src_.substr(begin, pos_ - begin) + "'");
      return false;
    }
    if (text.size() > 400) {
      diagnostics_.error("E104", t.range, "number literal longer than 400 characters");
      return false;
    }
    errno = 0;
    if (isFloat) {
      t.kind = TokenKind::Float;
      t.floatValue = std::strtod(text.c_str(), nullptr);
      if (!std::isfinite(t.floatValue)) {
        diagnostics_.error("E104", t.range, "number literal too large for a float");
        return false;
      }
    } else {
      t.kind = TokenKind::Int;
      // A literal's magnitude may be 2^63 so that "-9223372036854775808" is
      // expressible; the parser checks the sign.
      const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
      if (errno == ERANGE || v > 9223372036854775808ULL) {
        diagnostics_.error("E104", t.range, "integer literal does not fit in 64 bits");
        return false;
      }
      t.intValue = static_cast<std::int64_t>(v);  // 2^63 wraps to INT64_MIN; the parser negates it back
    }
    return true;
  }

  const std::string& src_;
  Diagnostics& diagnostics_;
  std::size_t pos_ = 0;
};

}  // namespace

std::vector<Token> lex(const SourceFile& file, Diagnostics& diagnostics) { return Lexer(file, diagnostics).run(); }

}  // namespace ails::dsl

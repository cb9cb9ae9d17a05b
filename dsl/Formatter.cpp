#include "dsl/Formatter.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ails::dsl {
namespace {

// Shortest text that reads back as the same double, always with a '.' or an exponent.
std::string floatText(double v) {
  char buffer[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  std::string s = buffer;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// Binding strength, weakest first, as in the grammar.
int precedence(const Expr& e) {
  switch (e.kind) {
    case Expr::Kind::Or: return 1;
    case Expr::Kind::And: return 2;
    case Expr::Kind::Not: return 3;
    case Expr::Kind::Binary:
      switch (e.op) {
        case TokenKind::Plus:
        case TokenKind::Minus: return 5;
        case TokenKind::Star:
        case TokenKind::Slash:
        case TokenKind::Percent: return 6;
        default: return 4;  // comparisons
      }
    case Expr::Kind::Negate: return 7;
    case Expr::Kind::IntLiteral: return e.intValue < 0 ? 7 : 9;
    case Expr::Kind::FloatLiteral: return std::signbit(e.floatValue) ? 7 : 9;
    default: return 9;
  }
}

class Formatter {
 public:
  std::string run(const Program& p, const std::string& name) {
    for (const Helper& h : p.helpers) helper(h);
    out_ += "ruin " + name + "(";
    for (std::size_t i = 0; i < p.params.size(); ++i) {
      const Param& param = p.params[i];
      if (i) out_ += ", ";
      out_ += param.name + ": " + (param.type == Type::Int ? "int" : "float") + " = ";
      out_ += param.type == Type::Int ? std::to_string(param.defaultValue.asInt())
                                      : floatText(param.defaultValue.asFloat());
    }
    out_ += ") ";
    block(p.body, 0);
    out_ += "\n";
    return out_;
  }

 private:
  void helper(const Helper& h) {
    out_ += "fn " + h.name + "(";
    for (std::size_t i = 0; i < h.params.size(); ++i)
      out_ += (i ? ", " : "") + h.params[i].name + ": " + typeSpelling(h.params[i].type);
    out_ += ") ";
    if (h.result != Type::Void) out_ += "-> " + typeSpelling(h.result) + " ";
    block(h.body, 0);
    out_ += "\n\n";
  }

  void indent(int level) { out_.append(static_cast<std::size_t>(level) * 4, ' '); }

  void block(const Block& statements, int level) {
    out_ += "{\n";
    for (const auto& s : statements) {
      indent(level + 1);
      statement(*s, level + 1);
      out_ += "\n";
    }
    indent(level);
    out_ += "}";
  }

  void statement(const Stmt& s, int level) {
    switch (s.kind) {
      case Stmt::Kind::Let: out_ += "let " + s.name + " = " + expr(*s.value, 0); break;
      case Stmt::Kind::Assign: out_ += s.name + " " + opText(s.op) + " " + expr(*s.value, 0); break;
      case Stmt::Kind::IndexAssign:
        out_ += s.name + "[" + expr(*s.index, 0) + "] " + opText(s.op) + " " + expr(*s.value, 0);
        break;
      case Stmt::Kind::Call: out_ += expr(*s.value, 0); break;
      case Stmt::Kind::If: ifStatement(s, level); break;
      case Stmt::Kind::While:
        out_ += "while " + expr(*s.value, 0) + " ";
        block(s.body, level);
        break;
      case Stmt::Kind::For:
        out_ += "for " + s.name + " in " + s.loopFunction + "(" + list(s.loopArgs) + ") ";
        block(s.body, level);
        break;
      case Stmt::Kind::Break: out_ += "break"; break;
      case Stmt::Kind::Continue: out_ += "continue"; break;
      case Stmt::Kind::Return: out_ += s.value ? "return " + expr(*s.value, 0) : "return"; break;
    }
  }

  void ifStatement(const Stmt& s, int level) {
    out_ += "if " + expr(*s.value, 0) + " ";
    block(s.body, level);
    if (s.elseBody.empty()) return;
    out_ += " else ";
    // `else if` and `else { if ... }` are the same program; both print as `else if`.
    if (s.elseBody.size() == 1 && s.elseBody[0]->kind == Stmt::Kind::If) {
      ifStatement(*s.elseBody[0], level);
    } else {
      block(s.elseBody, level);
    }
  }

  static const char* opText(TokenKind op) {
    switch (op) {
      case TokenKind::PlusAssign: return "+=";
      case TokenKind::MinusAssign: return "-=";
      case TokenKind::StarAssign: return "*=";
      case TokenKind::SlashAssign: return "/=";
      default: return "=";
    }
  }

  static const char* binaryText(TokenKind op) {
    switch (op) {
      case TokenKind::Plus: return "+";
      case TokenKind::Minus: return "-";
      case TokenKind::Star: return "*";
      case TokenKind::Slash: return "/";
      case TokenKind::Percent: return "%";
      case TokenKind::Equal: return "==";
      case TokenKind::NotEqual: return "!=";
      case TokenKind::Less: return "<";
      case TokenKind::LessEqual: return "<=";
      case TokenKind::Greater: return ">";
      case TokenKind::GreaterEqual: return ">=";
      default: return "?";
    }
  }

  std::string list(const std::vector<ExprPtr>& args) {
    std::string s;
    for (std::size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + expr(*args[i], 0);
    return s;
  }

  // The text of `e` where the context binds with strength `context`.
  std::string expr(const Expr& e, int context) {
    if (e.kind == Expr::Kind::ToFloat) return expr(*e.args[0], context);  // a promotion the checker made
    std::string s = bare(e);
    return precedence(e) < context ? "(" + s + ")" : s;
  }

  // `- -x`, not `-(-x)`, so that a chain of minuses costs no bracket depth
  // when read back; a minus before a literal keeps the literal in brackets,
  // or reading it back would fold the two into one negative literal.
  std::string negation(const Expr& operand) {
    // The checker's int-to-float promotion is not written: look through it.
    const Expr& written = operand.kind == Expr::Kind::ToFloat ? *operand.args[0] : operand;
    const bool literal = written.kind == Expr::Kind::IntLiteral || written.kind == Expr::Kind::FloatLiteral;
    if (written.kind == Expr::Kind::Negate || (literal && precedence(written) == 7)) return "- " + expr(operand, 7);
    if (literal) return "-(" + expr(operand, 0) + ")";
    return "-" + expr(operand, 8);
  }

  std::string bare(const Expr& e) {
    const int p = precedence(e);
    switch (e.kind) {
      case Expr::Kind::IntLiteral: return std::to_string(e.intValue);
      case Expr::Kind::FloatLiteral: return floatText(e.floatValue);
      case Expr::Kind::BoolLiteral: return e.boolValue ? "true" : "false";
      case Expr::Kind::Variable: return e.name;
      case Expr::Kind::Call:
      case Expr::Kind::HelperCall: return e.name + "(" + list(e.args) + ")";
      case Expr::Kind::Index: return expr(*e.args[0], 9) + "[" + expr(*e.args[1], 0) + "]";
      case Expr::Kind::Negate: return negation(*e.args[0]);
      case Expr::Kind::Not: return "not " + expr(*e.args[0], 3);
      case Expr::Kind::ToFloat: return "";  // handled in expr()
      case Expr::Kind::And: return expr(*e.args[0], p) + " and " + expr(*e.args[1], p + 1);
      case Expr::Kind::Or: return expr(*e.args[0], p) + " or " + expr(*e.args[1], p + 1);
      case Expr::Kind::Binary:
        // Left-associative: the right operand needs parentheses at equal
        // strength; comparisons do not chain, so both sides need them there.
        return expr(*e.args[0], p == 4 ? 5 : p) + " " + binaryText(e.op) + " " + expr(*e.args[1], p + 1);
    }
    return "";
  }

  std::string out_;
};

}  // namespace

std::string format(const Program& program) { return format(program, program.name); }

std::string format(const Program& program, const std::string& name) { return Formatter().run(program, name); }

}  // namespace ails::dsl

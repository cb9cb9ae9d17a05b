#include "dsl/Parser.h"

#include "dsl/Lexer.h"
#include "dsl/ParamLiteral.h"

#include <algorithm>

namespace ails::dsl {
namespace {

// Thrown after a syntax error has been reported, caught where the parser resynchronises.
struct SyntaxError {};
// Thrown when the nesting limit is hit: the whole parse stops.
struct TooDeep {};

class Parser {
 public:
  Parser(std::vector<Token> tokens, Diagnostics& diagnostics) : tokens_(std::move(tokens)), diagnostics_(diagnostics) {}

  // program ::= helper* "ruin" IDENT "(" param_list? ")" block
  std::optional<Program> program() {
    Program p;
    const std::size_t errorsBefore = diagnostics_.size();
    try {
      while (at(TokenKind::Fn)) p.helpers.push_back(helper());
      expect(TokenKind::Ruin, p.helpers.empty() ? "a heuristic starts with 'ruin NAME(...) {'"
                                                : "helpers ('fn') come first, then 'ruin NAME(...) {'");
      const Token& name = expect(TokenKind::Ident, "the heuristic's name");
      p.name = name.text;
      p.nameRange = name.range;
      expect(TokenKind::LParen, nullptr);
      if (!at(TokenKind::RParen)) paramList(p.params);
      expect(TokenKind::RParen, nullptr);
      p.body = block();
      if (at(TokenKind::Fn)) error(peek().range, "helpers ('fn') are defined before the 'ruin' block");
      if (!at(TokenKind::End)) error(peek().range, "text after the end of the heuristic");
    } catch (const SyntaxError&) {
    } catch (const TooDeep&) {
    }
    if (diagnostics_.size() != errorsBefore) return std::nullopt;
    return p;
  }

 private:
  const Token& peek(int ahead = 0) const { return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)]; }
  bool at(TokenKind kind) const { return peek().kind == kind; }
  const Token& advance() {
    const Token& t = peek();
    if (pos_ + 1 < tokens_.size()) ++pos_;
    return t;
  }
  bool accept(TokenKind kind) {
    if (!at(kind)) return false;
    advance();
    return true;
  }

  [[noreturn]] void error(SourceRange range, const std::string& message) {
    diagnostics_.error("E201", range, message);
    throw SyntaxError{};
  }
  std::string found() const {
    const Token& t = peek();
    if (t.kind == TokenKind::Ident) return "'" + t.text + "'";
    return spelling(t.kind);
  }
  const Token& expect(TokenKind kind, const char* context) {
    if (!at(kind)) {
      std::string message = std::string("expected ") + spelling(kind) + ", found " + found();
      if (context) message += std::string(" (") + context + ")";
      if (kind == TokenKind::Ident && peek().kind >= TokenKind::Ruin && peek().kind <= TokenKind::False)
        message += "; keywords cannot be used as names";
      error(peek().range, message);
    }
    return advance();
  }

  // One level of a nesting count for its lifetime; past the limit, E202 at
  // the current token ends the parse.
  class Level {
   public:
    Level(Parser& parser, int& count, int limit, const std::string& what) : count_(count) {
      if (++count_ > limit) {
        --count_;
        parser.diagnostics_.error("E202", parser.peek().range,
                                  "nested too deeply (the limit is " + std::to_string(limit) + " " + what + ")");
        throw TooDeep{};
      }
    }
    Level(const Level&) = delete;
    Level& operator=(const Level&) = delete;
    ~Level() { --count_; }

   private:
    int& count_;
  };
  Level bracket() { return Level(*this, brackets_, kMaxBracketDepth, kBrackets); }
  static constexpr const char* kBrackets = "parentheses, brackets and argument lists inside one another";
  static constexpr const char* kStatements = "'else if' branches and blocks around a statement";

  // param_list ::= param ( "," param )* ","?
  // param      ::= IDENT ":" ( "int" "=" "-"? INTEGER | "float" "=" "-"? NUMBER )
  void paramList(std::vector<Param>& params) {
    do {
      if (at(TokenKind::RParen)) break;
      Param param;
      const Token& name = expect(TokenKind::Ident, "a parameter name");
      param.name = name.text;
      expect(TokenKind::Colon, "a parameter is written 'name: float = 2.0'");
      const Token& type = expect(TokenKind::Ident, "a parameter type: int or float");
      if (type.text == "int")
        param.type = Type::Int;
      else if (type.text == "float")
        param.type = Type::Float;
      else
        error(type.range, "a parameter's type is int or float, not '" + type.text + "'");
      expect(TokenKind::Assign, "every parameter needs a default value, as in 'step: float = 2.0'");
      const std::uint32_t valueBegin = peek().range.begin;
      const bool negative = accept(TokenKind::Minus);
      if (!at(TokenKind::Int) && !at(TokenKind::Float))
        error(peek().range, "expected a number as the parameter's default, found " + found());
      const Token& value = advance();
      std::string problem;
      if (const auto v = paramValueOf(param.type, negative, value, problem))
        param.defaultValue = *v;
      else
        diagnostics_.error(
            "E104", {valueBegin, value.range.end},
            std::string("the default of ") + typeName(param.type) + " parameter '" + param.name + "' is " + problem);
      param.range = {name.range.begin, value.range.end};
      params.push_back(std::move(param));
    } while (accept(TokenKind::Comma));
  }

  // helper ::= "fn" IDENT "(" helper_params? ")" ( "->" type )? block
  Helper helper() {
    advance();
    Helper h;
    const Token& name = expect(TokenKind::Ident, "a helper is written 'fn name(p: type, ...) -> type { ... }'");
    h.name = name.text;
    h.nameRange = name.range;
    expect(TokenKind::LParen, nullptr);
    if (!at(TokenKind::RParen)) helperParams(h.params);
    expect(TokenKind::RParen, nullptr);
    if (accept(TokenKind::Arrow)) {
      const std::uint32_t begin = peek().range.begin;
      h.result = type("a helper's result type");
      if (isArray(h.result)) error({begin, previousEnd()}, "a helper returns a single value, not an array");
      h.resultRange = {begin, previousEnd()};
    }
    helper_ = &h;
    h.body = block();
    helper_ = nullptr;
    h.endRange = tokens_[pos_ - 1].range;
    return h;
  }

  // helper_params ::= helper_param ( "," helper_param )* ","?
  // helper_param  ::= IDENT ":" type
  void helperParams(std::vector<HelperParam>& params) {
    do {
      if (at(TokenKind::RParen)) break;
      HelperParam param;
      const Token& name = expect(TokenKind::Ident, "a parameter name");
      param.name = name.text;
      expect(TokenKind::Colon, "a helper's parameter is written 'name: type', as in 'c: customer'");
      param.type = type("a parameter type");
      param.range = {name.range.begin, previousEnd()};
      params.push_back(std::move(param));
    } while (accept(TokenKind::Comma));
  }

  // type ::= "int" | "float" | "bool" | "customer" | "route"
  //        | ( "array" | "route_array" ) "(" ( "int" | "float" | "bool" ) ")"
  Type type(const char* what) {
    static constexpr const char* kTypes =
        "int, float, bool, customer, route, array(int | float | bool) or route_array(int | float | bool)";
    const Token& t = expect(TokenKind::Ident, what);
    if (t.text == "array" || t.text == "route_array") {
      expect(TokenKind::LParen, "an array type is written array(float) or route_array(float)");
      const Token& element = expect(TokenKind::Ident, "an array's element type: int, float or bool");
      const Type e = scalarType(element.text);
      if (e != Type::Int && e != Type::Float && e != Type::Bool)
        error(element.range, "an array holds ints, floats or bools, not '" + element.text + "'");
      expect(TokenKind::RParen, nullptr);
      return t.text == "array" ? arrayOf(e) : routeArrayOf(e);
    }
    const Type scalar = scalarType(t.text);
    if (scalar == Type::Error) error(t.range, std::string(what) + " is " + kTypes + ", not '" + t.text + "'");
    return scalar;
  }
  static Type scalarType(const std::string& name) {
    if (name == "int") return Type::Int;
    if (name == "float") return Type::Float;
    if (name == "bool") return Type::Bool;
    if (name == "customer") return Type::Customer;
    if (name == "route") return Type::Route;
    return Type::Error;
  }

  // block ::= "{" statement* "}"
  Block block() {
    const Level nested(*this, blocks_, kMaxBlockDepth, "blocks inside one another");
    const Level depth(*this, statementDepth_, kMaxStatementDepth, kStatements);
    expect(TokenKind::LBrace, nullptr);
    Block statements;
    while (!at(TokenKind::RBrace) && !at(TokenKind::End)) {
      try {
        statements.push_back(statement());
      } catch (const SyntaxError&) {
        synchronise();
      }
    }
    expect(TokenKind::RBrace, "unclosed '{'");
    return statements;
  }

  // Skips to where a statement can start again: after a ';' or before a
  // keyword that starts one, a '}' or the end.
  void synchronise() {
    while (true) {
      switch (peek().kind) {
        case TokenKind::End:
        case TokenKind::RBrace:
        case TokenKind::Let:
        case TokenKind::If:
        case TokenKind::While:
        case TokenKind::For:
        case TokenKind::Break:
        case TokenKind::Continue:
        case TokenKind::Return: return;
        case TokenKind::Semicolon: advance(); return;
        case TokenKind::LBrace: {
          // Skip a whole nested block so that its '}' does not end ours.
          int open = 0;
          do {
            if (at(TokenKind::LBrace)) ++open;
            if (at(TokenKind::RBrace)) --open;
            advance();
          } while (open > 0 && !at(TokenKind::End));
          return;
        }
        default: advance();
      }
    }
  }

  StmtPtr make(Stmt::Kind kind, SourceRange begin) {
    auto s = std::make_unique<Stmt>();
    s->kind = kind;
    s->range = begin;
    return s;
  }
  void finish(Stmt& s) { s.range.end = previousEnd(); }
  std::uint32_t previousEnd() const { return pos_ == 0 ? 0 : tokens_[pos_ - 1].range.end; }

  // statement ::= ( let | assign_or_call | if | while | for
  //               | "break" | "continue" | return ) ";"?
  // return    ::= "return"  (the last token of its line, or followed by ";" or "}")
  StmtPtr statement() {
    StmtPtr s;
    const SourceRange start = peek().range;
    switch (peek().kind) {
      case TokenKind::Let: s = let(); break;
      case TokenKind::If: s = ifStatement(); break;
      case TokenKind::While: s = whileStatement(); break;
      case TokenKind::For: s = forStatement(); break;
      case TokenKind::Break:
        advance();
        s = make(Stmt::Kind::Break, start);
        break;
      case TokenKind::Continue:
        advance();
        s = make(Stmt::Kind::Continue, start);
        break;
      case TokenKind::Return:
        // A line end ends 'return', so that nothing after it on its line is taken for a value.
        advance();
        s = make(Stmt::Kind::Return, start);
        returnValue(*s);
        break;
      case TokenKind::Ident: s = assignOrCall(); break;
      case TokenKind::Else: error(start, "'else' without an 'if' before it");
      default: error(start, "expected a statement, found " + found());
    }
    accept(TokenKind::Semicolon);
    return s;
  }

  // In a helper with a result, `return` is followed by the value on its line;
  // elsewhere it takes none, and the line end or a ';' or '}' follows it.
  void returnValue(Stmt& s) {
    const bool ended = peek().afterLineBreak || at(TokenKind::Semicolon) || at(TokenKind::RBrace);
    if (helper_ && helper_->result != Type::Void) {
      if (ended)
        error(s.range, "helper '" + helper_->name + "' returns " + withArticle(helper_->result) +
                           ": write 'return VALUE', the value on the same line");
      s.value = expr();
      finish(s);
      return;
    }
    if (ended) return;
    if (helper_)
      error(peek().range, "'return' in helper '" + helper_->name + "' takes no value: declare its result as in 'fn " +
                              helper_->name + "(...) -> float'");
    error(peek().range, "'return' takes no value: the selection is the result");
  }

  // let ::= "let" IDENT "=" expr
  StmtPtr let() {
    auto s = make(Stmt::Kind::Let, advance().range);
    const Token& name = expect(TokenKind::Ident, "'let' is followed by the new variable's name");
    s->name = name.text;
    s->nameRange = name.range;
    if (at(TokenKind::Colon)) error(peek().range, "write 'let x = value': a variable's type comes from its value");
    expect(TokenKind::Assign, "a variable is declared with a value: 'let x = 0'");
    s->value = expr();
    finish(*s);
    return s;
  }

  static bool isAssignOp(TokenKind k) {
    return k == TokenKind::Assign || k == TokenKind::PlusAssign || k == TokenKind::MinusAssign ||
           k == TokenKind::StarAssign || k == TokenKind::SlashAssign;
  }

  // assign_or_call ::= IDENT ( call_args | ( "[" expr "]" )? ASSIGN_OP expr )
  StmtPtr assignOrCall() {
    const Token& name = advance();
    if (at(TokenKind::LParen)) {
      auto s = make(Stmt::Kind::Call, name.range);
      s->value = callRest(name);
      finish(*s);
      return s;
    }
    auto s = make(Stmt::Kind::Assign, name.range);
    s->name = name.text;
    s->nameRange = name.range;
    if (accept(TokenKind::LBracket)) {
      s->kind = Stmt::Kind::IndexAssign;
      s->index = expr();
      expect(TokenKind::RBracket, nullptr);
    }
    if (!isAssignOp(peek().kind)) {
      if (at(TokenKind::Equal)) error(peek().range, "'==' compares; assignment is '='");
      error(peek().range, "expected '=' or a call after '" + name.text + "', found " + found());
    }
    s->op = advance().kind;
    s->value = expr();
    finish(*s);
    return s;
  }

  // if ::= "if" expr block ( "else" ( if | block ) )?
  StmtPtr ifStatement() {
    auto s = make(Stmt::Kind::If, advance().range);
    s->value = expr();
    s->body = block();
    if (accept(TokenKind::Else)) {
      if (at(TokenKind::If)) {
        const Level link(*this, statementDepth_, kMaxStatementDepth, kStatements);
        s->elseBody.push_back(ifStatement());
      } else {
        s->elseBody = block();
      }
    }
    finish(*s);
    return s;
  }

  // while ::= "while" expr block
  StmtPtr whileStatement() {
    auto s = make(Stmt::Kind::While, advance().range);
    s->value = expr();
    s->body = block();
    finish(*s);
    return s;
  }

  // for ::= "for" IDENT "in" IDENT call_args block
  StmtPtr forStatement() {
    auto s = make(Stmt::Kind::For, advance().range);
    const Token& name = expect(TokenKind::Ident, "the loop variable");
    s->name = name.text;
    s->nameRange = name.range;
    expect(TokenKind::In, "a loop reads 'for c in neighbours(x) { ... }'");
    const Token& source =
        expect(TokenKind::Ident, "a loop runs over neighbours(c), customers(), route_customers(r) or range(a, b)");
    s->loopFunction = source.text;
    const SourceRange sourceStart = source.range;
    if (!at(TokenKind::LParen))
      error(peek().range, "expected '(' after '" + source.text + "': loops run over calls such as customers()");
    s->loopArgs = callArgs();
    s->loopRange = {sourceStart.begin, previousEnd()};
    s->body = block();
    finish(*s);
    return s;
  }

  ExprPtr makeExpr(Expr::Kind kind, SourceRange range) {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->range = range;
    return e;
  }
  // A new node over `operands`, whose height is bounded: the passes recurse along it.
  ExprPtr node(Expr::Kind kind, SourceRange range, std::vector<ExprPtr> operands) {
    auto e = makeExpr(kind, range);
    for (const auto& a : operands) e->height = std::max(e->height, a->height + 1);
    if (e->height > kMaxExpressionHeight) {
      diagnostics_.error("E202", e->range,
                         "expression nested too deeply (the limit is " + std::to_string(kMaxExpressionHeight) +
                             " operations inside one another; in a + b + c the first '+' is inside the second)");
      throw TooDeep{};
    }
    e->args = std::move(operands);
    return e;
  }
  ExprPtr combine(Expr::Kind kind, TokenKind op, ExprPtr left, ExprPtr right) {
    const SourceRange range{left->range.begin, right->range.end};
    std::vector<ExprPtr> operands;
    operands.push_back(std::move(left));
    operands.push_back(std::move(right));
    auto e = node(kind, range, std::move(operands));
    e->op = op;
    return e;
  }
  // `operand` under the prefix operators (innermost last), without recursion.
  ExprPtr prefixed(Expr::Kind kind, const std::vector<SourceRange>& operators, ExprPtr operand) {
    for (auto op = operators.rbegin(); op != operators.rend(); ++op) {
      const SourceRange range{op->begin, operand->range.end};
      std::vector<ExprPtr> operands;
      operands.push_back(std::move(operand));
      operand = node(kind, range, std::move(operands));
    }
    return operand;
  }

  // expr ::= and_expr ( "or" and_expr )*
  ExprPtr expr() {
    ExprPtr left = andExpr();
    while (accept(TokenKind::Or)) left = combine(Expr::Kind::Or, TokenKind::Or, std::move(left), andExpr());
    return left;
  }

  // and_expr ::= not_expr ( "and" not_expr )*
  ExprPtr andExpr() {
    ExprPtr left = notExpr();
    while (accept(TokenKind::And)) left = combine(Expr::Kind::And, TokenKind::And, std::move(left), notExpr());
    return left;
  }

  // not_expr ::= "not" not_expr | comparison
  ExprPtr notExpr() {
    std::vector<SourceRange> nots;
    while (at(TokenKind::Not)) nots.push_back(advance().range);
    return prefixed(Expr::Kind::Not, nots, comparison());
  }

  static bool isCompare(TokenKind k) {
    return k == TokenKind::Equal || k == TokenKind::NotEqual || k == TokenKind::Less || k == TokenKind::LessEqual ||
           k == TokenKind::Greater || k == TokenKind::GreaterEqual;
  }

  // comparison ::= sum ( COMPARE_OP sum )?
  ExprPtr comparison() {
    ExprPtr left = sum();
    if (isCompare(peek().kind)) {
      const TokenKind op = advance().kind;
      left = combine(Expr::Kind::Binary, op, std::move(left), sum());
      if (isCompare(peek().kind)) error(peek().range, "comparisons do not chain: write 'a < b and b < c'");
    }
    return left;
  }

  // sum ::= product ( ( "+" | "-" ) product )*
  ExprPtr sum() {
    ExprPtr left = product();
    while (at(TokenKind::Plus) || at(TokenKind::Minus)) {
      const TokenKind op = advance().kind;
      left = combine(Expr::Kind::Binary, op, std::move(left), product());
    }
    return left;
  }

  // product ::= unary ( ( "*" | "/" | "%" ) unary )*
  ExprPtr product() {
    ExprPtr left = unary();
    while (at(TokenKind::Star) || at(TokenKind::Slash) || at(TokenKind::Percent)) {
      const TokenKind op = advance().kind;
      left = combine(Expr::Kind::Binary, op, std::move(left), unary());
    }
    return left;
  }

  // unary ::= "-" unary | postfix
  ExprPtr unary() {
    std::vector<SourceRange> minuses;
    while (at(TokenKind::Minus)) minuses.push_back(advance().range);
    if (minuses.empty() || (!at(TokenKind::Int) && !at(TokenKind::Float)))
      return prefixed(Expr::Kind::Negate, minuses, postfix());
    // A negative literal is one literal, so that the most negative int is expressible.
    const Token& value = advance();
    const SourceRange range{minuses.back().begin, value.range.end};
    minuses.pop_back();
    auto e = makeExpr(value.kind == TokenKind::Int ? Expr::Kind::IntLiteral : Expr::Kind::FloatLiteral, range);
    e->intValue = static_cast<std::int64_t>(0ULL - static_cast<std::uint64_t>(value.intValue));
    e->floatValue = -value.floatValue;
    return prefixed(Expr::Kind::Negate, minuses, postfixRest(std::move(e)));
  }

  // postfix ::= primary ( "[" expr "]" )?
  ExprPtr postfix() { return postfixRest(primary()); }
  ExprPtr postfixRest(ExprPtr base) {
    if (!at(TokenKind::LBracket)) return base;
    const Level nested = bracket();
    advance();
    ExprPtr index = expr();
    const Token& close = expect(TokenKind::RBracket, nullptr);
    const SourceRange range{base->range.begin, close.range.end};
    std::vector<ExprPtr> operands;
    operands.push_back(std::move(base));
    operands.push_back(std::move(index));
    auto e = node(Expr::Kind::Index, range, std::move(operands));
    if (at(TokenKind::LBracket)) error(peek().range, "arrays have one dimension");
    return e;
  }

  // primary ::= NUMBER | "true" | "false" | IDENT call_args? | "(" expr ")"
  ExprPtr primary() {
    const Token& t = peek();
    switch (t.kind) {
      case TokenKind::Int: {
        advance();
        if (t.intValue < 0) {
          diagnostics_.error("E104", t.range, "integer literal does not fit in 64 bits");
          throw SyntaxError{};
        }
        auto e = makeExpr(Expr::Kind::IntLiteral, t.range);
        e->intValue = t.intValue;
        return e;
      }
      case TokenKind::Float: {
        advance();
        auto e = makeExpr(Expr::Kind::FloatLiteral, t.range);
        e->floatValue = t.floatValue;
        return e;
      }
      case TokenKind::True:
      case TokenKind::False: {
        advance();
        auto e = makeExpr(Expr::Kind::BoolLiteral, t.range);
        e->boolValue = t.kind == TokenKind::True;
        return e;
      }
      case TokenKind::Ident: {
        const Token& name = advance();
        if (at(TokenKind::LParen)) return callRest(name);
        auto e = makeExpr(Expr::Kind::Variable, name.range);
        e->name = name.text;
        return e;
      }
      case TokenKind::LParen: {
        const Level nested = bracket();
        advance();
        ExprPtr inner = expr();
        expect(TokenKind::RParen, "unclosed '('");
        return inner;
      }
      default: error(t.range, "expected a value, found " + found());
    }
  }

  ExprPtr callRest(const Token& name) {
    std::vector<ExprPtr> args = callArgs();
    auto e = node(Expr::Kind::Call, {name.range.begin, previousEnd()}, std::move(args));
    e->name = name.text;
    return e;
  }

  // call_args ::= "(" ( expr ( "," expr )* )? ")"
  std::vector<ExprPtr> callArgs() {
    const Level nested = bracket();
    expect(TokenKind::LParen, nullptr);
    std::vector<ExprPtr> args;
    if (!at(TokenKind::RParen)) {
      do {
        args.push_back(expr());
        if (args.size() > 8) error(args.back()->range, "too many arguments");
      } while (accept(TokenKind::Comma));
    }
    expect(TokenKind::RParen, "unclosed '(' of a call");
    return args;
  }

  std::vector<Token> tokens_;
  Diagnostics& diagnostics_;
  std::size_t pos_ = 0;
  // Both start below zero: the heuristic's own block is not counted.
  int blocks_ = -1;
  int statementDepth_ = -1;
  int brackets_ = 0;
  const Helper* helper_ = nullptr;  // the helper whose body is being parsed
};

}  // namespace

std::optional<Program> parse(const SourceFile& file, Diagnostics& diagnostics) {
  const std::size_t before = diagnostics.size();
  std::vector<Token> tokens = lex(file, diagnostics);
  // Parsing around a dropped token would only report its echoes.
  if (diagnostics.size() != before) return std::nullopt;
  return Parser(std::move(tokens), diagnostics).program();
}

}  // namespace ails::dsl

#include "dsl/Checker.h"

#include "dsl/Builtins.h"

#include <algorithm>
#include <cstdlib>
#include <map>

namespace ails::dsl {
namespace {

// "Did you mean" hints name a candidate within this edit distance. Their
// cost is bounded: only names whose length is within the distance are
// compared, each in O(length x distance), at most kMaxHintCandidates of them
// per hint, and only for errors that are kept (Diagnostics).
constexpr int kHintDistance = 2;
constexpr int kMaxHintCandidates = 1000;

// The Levenshtein distance of a and b when it is at most `limit`, else limit + 1:
// only the cells within `limit` of the diagonal can be that close.
int boundedEditDistance(std::string_view a, std::string_view b, int limit) {
  const int n = static_cast<int>(a.size());
  const int m = static_cast<int>(b.size());
  if (std::abs(n - m) > limit) return limit + 1;
  const int far = limit + 1;
  std::vector<int> previous(m + 2, far), current(m + 2, far);
  for (int j = 0; j <= std::min(m, limit); ++j) previous[j] = j;
  for (int i = 1; i <= n; ++i) {
    const int lo = std::max(1, i - limit);
    const int hi = std::min(m, i + limit);
    current[lo - 1] = lo == 1 ? std::min(i, far) : far;
    int best = current[lo - 1];
    for (int j = lo; j <= hi; ++j) {
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      current[j] = std::min(current[j], far);
      best = std::min(best, current[j]);
    }
    current[hi + 1] = far;
    if (best >= far) return far;
    std::swap(previous, current);
  }
  return previous[m];
}

std::string suggestion(std::string_view name, const std::vector<std::string_view>& candidates) {
  std::string_view best;
  int bestDistance = kHintDistance + 1;
  int compared = 0;
  for (const auto c : candidates) {
    if (std::abs(static_cast<int>(c.size()) - static_cast<int>(name.size())) > kHintDistance) continue;
    if (++compared > kMaxHintCandidates) break;
    const int d = boundedEditDistance(name, c, kHintDistance);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best.empty() ? "" : "; did you mean '" + std::string(best) + "'?";
}

struct Variable {
  int slot;
  bool readOnly;
  const char* role;  // why it is read-only
};

class Checker {
 public:
  Checker(Program& program, Diagnostics& diagnostics, const SourceFile* file)
      : program_(program), diagnostics_(diagnostics), file_(file) {}

  void run() {
    scopes_.emplace_back();
    declare("omega", Type::Int, true, "omega, the number of customers to select,");
    // Helpers see omega, not the heuristic's parameters (declared after them).
    const auto globals = scopes_;
    for (auto& param : program_.params) {
      if (scopes_.back().count(param.name))
        error("E308", param.range, "parameter '" + param.name + "' is declared twice");
      param.slot = declare(param.name, param.type, true, "a parameter");
    }
    auto ruinScopes = std::move(scopes_);
    for (std::size_t h = 0; h < program_.helpers.size(); ++h)
      if (!findBuiltin(program_.helpers[h].name)) helperIndex_.emplace(program_.helpers[h].name, static_cast<int>(h));
    for (std::size_t h = 0; h < program_.helpers.size(); ++h) {
      scopes_ = globals;
      helper(static_cast<int>(h));
    }
    scopes_ = std::move(ruinScopes);
    current_ = -1;
    block(program_.body);
  }

 private:
  void error(const char* code, SourceRange range, std::string message) {
    diagnostics_.error(code, range, std::move(message));
  }

  // "2:5" where a file is known, for messages that name a second place.
  std::string place(SourceRange range) const {
    if (!file_) return "";
    const LineColumn at = file_->locate(range.begin);
    return " (at " + std::to_string(at.line) + ":" + std::to_string(at.column) + ")";
  }

  void helper(int index) {
    Helper& h = program_.helpers[index];
    const auto first = helperIndex_.find(h.name);
    if (findBuiltin(h.name) || isLoopSource(h.name))
      error("E308", h.nameRange, "'" + h.name + "' is a built-in; give the helper another name");
    else if (first != helperIndex_.end() && first->second != index)
      error("E308", h.nameRange,
            "helper '" + h.name + "' is already defined" + place(program_.helpers[first->second].nameRange) +
                "; give this one another name");
    current_ = index;
    scopes_.emplace_back();
    for (auto& param : h.params) {
      if (scopes_.back().count(param.name))
        error("E308", param.range, "parameter '" + param.name + "' is declared twice");
      const int slot = static_cast<int>(program_.slotTypes.size());
      program_.slotTypes.push_back(param.type);
      program_.arrayIndexOfSlot.push_back(-1);  // an array parameter names the caller's array
      scopes_.back()[param.name] = {slot, false, ""};
      param.slot = slot;
    }
    if (h.result != Type::Void) {
      h.resultSlot = static_cast<int>(program_.slotTypes.size());
      program_.slotTypes.push_back(h.result);
      program_.arrayIndexOfSlot.push_back(-1);
    }
    block(h.body);
    scopes_.pop_back();
    if (h.result != Type::Void && !alwaysReturns(h.body))
      error("E311", h.endRange,
            "helper '" + h.name + "' can reach its end without returning " + withArticle(h.result) +
                ": end every path with 'return VALUE' (a loop is not a path that returns)");
  }

  static bool alwaysReturns(const Block& statements) {
    for (const auto& s : statements) {
      if (s->kind == Stmt::Kind::Return) return true;
      if (s->kind == Stmt::Kind::If && !s->elseBody.empty() && alwaysReturns(s->body) && alwaysReturns(s->elseBody))
        return true;
    }
    return false;
  }

  static bool isLoopSource(const std::string& name) {
    const auto& sources = loopSources();
    return std::any_of(sources.begin(), sources.end(), [&](const LoopSourceInfo& l) { return l.name == name; });
  }

  // Helpers the code being checked may call: those defined before it.
  int callableHelpers() const { return current_ < 0 ? static_cast<int>(program_.helpers.size()) : current_; }

  static std::string signature(const Helper& h) {
    std::string s = h.name + "(";
    for (std::size_t i = 0; i < h.params.size(); ++i)
      s += (i ? ", " : "") + h.params[i].name + ": " + typeSpelling(h.params[i].type);
    s += ")";
    if (h.result != Type::Void) s += std::string(" -> ") + typeName(h.result);
    return s;
  }

  // An argument for an array parameter of a helper or of fill: the caller's
  // array variable itself, without the "used through its elements" error that
  // an array as a value gets.
  Type arrayArgument(Expr& a) {
    if (a.kind == Expr::Kind::Variable)
      if (const Variable* v = lookup(a.name); v && isArray(program_.slotTypes[v->slot])) {
        a.slot = v->slot;
        a.type = program_.slotTypes[v->slot];
        return a.type;
      }
    return expr(a);
  }

  Type helperCall(Expr& e, int index) {
    const Helper& h = program_.helpers[index];
    std::vector<Type> argTypes;
    for (std::size_t i = 0; i < e.args.size(); ++i)
      argTypes.push_back(i < h.params.size() && isArray(h.params[i].type) ? arrayArgument(*e.args[i])
                                                                          : expr(*e.args[i]));
    if (index >= callableHelpers()) {
      const Helper& caller = program_.helpers[current_];
      error("E312", e.range,
            index == current_
                ? "helper '" + h.name + "' calls itself; helpers cannot recurse (loop instead)"
                : "helper '" + h.name + "'" + place(h.nameRange) + " is defined after helper '" + caller.name + "'" +
                      place(caller.nameRange) + ", which calls it; a helper calls only helpers defined above it");
      return Type::Error;
    }
    e.kind = Expr::Kind::HelperCall;
    e.helper = index;
    if (argTypes.size() != h.params.size()) {
      error("E303", e.range,
            signature(h) + " takes " + std::to_string(h.params.size()) + " argument(s), not " +
                std::to_string(argTypes.size()));
      return Type::Error;
    }
    bool ok = true;
    for (std::size_t i = 0; i < argTypes.size(); ++i) {
      const Type want = h.params[i].type;
      if (argTypes[i] == Type::Error) {
        ok = false;
      } else if (isArray(want) ? argTypes[i] != want : !convertible(e.args[i], argTypes[i], want)) {
        error("E304", e.args[i]->range,
              "argument " + std::to_string(i + 1) + " of " + signature(h) + " is " + withArticle(argTypes[i]) +
                  ", not " + withArticle(want) + (isArray(want) ? " variable" : ""));
        ok = false;
      }
    }
    return ok ? h.result : Type::Error;
  }

  int declare(const std::string& name, Type type, bool readOnly, const char* role) {
    const int slot = static_cast<int>(program_.slotTypes.size());
    program_.slotTypes.push_back(type);
    program_.arrayIndexOfSlot.push_back(isArray(type) ? program_.numArrays++ : -1);
    scopes_.back()[name] = {slot, readOnly, role};
    return slot;
  }

  const Variable* lookup(const std::string& name) const {
    for (auto scope = scopes_.rbegin(); scope != scopes_.rend(); ++scope) {
      const auto it = scope->find(name);
      if (it != scope->end()) return &it->second;
    }
    return nullptr;
  }

  // Innermost scope first, so that the hint's candidate cap keeps the nearest names.
  std::vector<std::string_view> visibleNames() const {
    std::vector<std::string_view> names;
    for (auto scope = scopes_.rbegin(); scope != scopes_.rend(); ++scope)
      for (const auto& [name, v] : *scope) names.push_back(name);
    return names;
  }

  // A hint is worked out only for an error that Diagnostics will keep.
  bool hintWanted() const { return diagnostics_.size() < kMaxKeptDiagnostics; }

  int newSite(SourceRange range) {
    program_.sites.push_back(range);
    return static_cast<int>(program_.sites.size()) - 1;
  }

  void block(Block& statements) {
    scopes_.emplace_back();
    for (auto& s : statements) statement(*s);
    scopes_.pop_back();
  }

  void statement(Stmt& s) {
    switch (s.kind) {
      case Stmt::Kind::Let: {
        const Type type = expr(*s.value);
        if (type == Type::Void) error("E306", s.value->range, "this call gives no value to store");
        if (scopes_.back().count(s.name))
          error("E308", s.nameRange,
                "'" + s.name + "' is already declared in this block; assign with '" + s.name + " = ...'");
        s.slot = declare(s.name, type == Type::Void ? Type::Error : type, false, "");
        break;
      }
      case Stmt::Kind::Assign: assign(s); break;
      case Stmt::Kind::IndexAssign: indexAssign(s); break;
      case Stmt::Kind::Call: expr(*s.value); break;
      case Stmt::Kind::If:
        condition(*s.value, "'if'");
        block(s.body);
        block(s.elseBody);
        break;
      case Stmt::Kind::While:
        condition(*s.value, "'while'");
        s.site = newSite({s.range.begin, s.value->range.end});
        ++loopDepth_;
        block(s.body);
        --loopDepth_;
        break;
      case Stmt::Kind::For: forLoop(s); break;
      case Stmt::Kind::Break:
      case Stmt::Kind::Continue:
        if (loopDepth_ == 0)
          error("E309", s.range,
                std::string(s.kind == Stmt::Kind::Break ? "'break'" : "'continue'") +
                    " outside a loop (use 'return' to end the heuristic)");
        break;
      case Stmt::Kind::Return:
        if (s.value) {
          const Helper& h = program_.helpers[current_];
          const Type t = expr(*s.value);
          s.slot = h.resultSlot;
          if (!convertible(s.value, t, h.result))
            error("E307", s.value->range,
                  "helper '" + h.name + "' returns " + withArticle(h.result) + ", not " + withArticle(t));
        }
        break;
    }
  }

  const Variable* assignable(const Stmt& s) {
    const Variable* v = lookup(s.name);
    if (!v) {
      error("E301", s.nameRange, "unknown variable '" + s.name + "'; declare it first with 'let " + s.name + " = ...'");
      return nullptr;
    }
    if (v->readOnly) {
      error("E305", s.nameRange, "cannot assign to '" + s.name + "': it is " + v->role + " and read-only");
      return nullptr;
    }
    return v;
  }

  // Converts an int value to float in place where a float is wanted.
  void promote(ExprPtr& e) {
    auto conversion = std::make_unique<Expr>();
    conversion->kind = Expr::Kind::ToFloat;
    conversion->range = e->range;
    conversion->height = e->height + 1;
    conversion->type = Type::Float;
    conversion->args.push_back(std::move(e));
    e = std::move(conversion);
  }

  // Checks that `e` (already typed `have`) can be stored where `want` is expected.
  bool convertible(ExprPtr& e, Type have, Type want) {
    if (have == Type::Error || want == Type::Error) return true;
    if (have == want) return true;
    if (have == Type::Int && want == Type::Float) {
      promote(e);
      return true;
    }
    return false;
  }

  void assign(Stmt& s) {
    const Type value = expr(*s.value);
    const Variable* v = assignable(s);
    if (!v) return;
    s.slot = v->slot;
    const Type target = program_.slotTypes[v->slot];
    if (isArray(target)) {
      error("E310", s.nameRange, "an array cannot be assigned; assign its elements: " + s.name + "[i] = ...");
      return;
    }
    compoundOrPlain(s, target, value);
  }

  void compoundOrPlain(Stmt& s, Type target, Type value) {
    if (s.op != TokenKind::Assign && target != Type::Error && !isNumeric(target)) {
      error("E307", s.range, std::string(spelling(s.op)) + " needs a number on the left, not " + withArticle(target));
      return;
    }
    if (value == Type::Void) {
      error("E306", s.value->range, "this call gives no value to store");
      return;
    }
    if (!convertible(s.value, value, target))
      error("E307", s.value->range,
            "cannot store " + withArticle(value) + " in '" + s.name + "', which holds " + withArticle(target) +
                (target == Type::Int && value == Type::Float
                     ? " (use int(...) to truncate, or declare it with a float value such as 0.0)"
                     : ""));
  }

  void indexAssign(Stmt& s) {
    const Type value = expr(*s.value);
    const Type index = expr(*s.index);
    const Variable* v = lookup(s.name);
    if (!v) {
      error("E301", s.nameRange, "unknown array '" + s.name + "'");
      return;
    }
    s.slot = v->slot;
    const Type target = program_.slotTypes[v->slot];
    if (target == Type::Error) return;
    if (!isArray(target)) {
      error("E310", s.nameRange, "'" + s.name + "' is " + withArticle(target) + ", not an array");
      return;
    }
    checkIndex(*s.index, index, s.name, target);
    s.site = newSite({s.nameRange.begin, s.index->range.end + 1});
    compoundOrPlain(s, elementType(target), value);
  }

  // A node array is indexed by a customer or an int, a route array by a route or an int.
  void checkIndex(const Expr& e, Type t, const std::string& name, Type array) {
    if (t == Type::Error || t == Type::Int) return;
    if (isRouteArray(array) && t != Type::Route)
      error("E307", e.range,
            "'" + name + "' is " + withArticle(array) + " (one element per route), indexed by a route or an int, not " +
                withArticle(t));
    else if (!isRouteArray(array) && t != Type::Customer)
      error("E307", e.range,
            t == Type::Route ? "'" + name + "' is " + withArticle(array) +
                                   " (one element per node), indexed by a customer or an int, not a route "
                                   "(a route_array(init) is indexed by route)"
                             : "an array index is an int or a customer, not " + withArticle(t));
  }

  void condition(Expr& e, const char* where) {
    const Type t = expr(e);
    if (t != Type::Error && t != Type::Bool)
      error("E307", e.range, std::string("the condition of ") + where + " must be a bool, not " + withArticle(t));
  }

  void forLoop(Stmt& s) {
    const auto& sources = loopSources();
    const auto source =
        std::find_if(sources.begin(), sources.end(), [&](const LoopSourceInfo& l) { return l.name == s.loopFunction; });
    std::vector<Type> argTypes;
    for (auto& a : s.loopArgs) argTypes.push_back(expr(*a));
    Type element = Type::Error;
    if (source == sources.end()) {
      std::vector<std::string_view> names;
      for (const auto& l : sources) names.push_back(l.name);
      error("E302", s.loopRange,
            "a loop cannot run over '" + s.loopFunction +
                "(...)'; it runs over neighbours(c), customers(), "
                "route_customers(r) or range(lo, hi)" +
                (hintWanted() ? suggestion(s.loopFunction, names) : ""));
    } else {
      s.loopSource = static_cast<LoopSource>(source - sources.begin());
      element = source->element;
      if (argTypes.size() != source->params.size()) {
        error("E303", s.loopRange,
              std::string(source->name) + "(...) takes " + std::to_string(source->params.size()) +
                  " argument(s), not " + std::to_string(argTypes.size()));
      } else {
        for (std::size_t i = 0; i < argTypes.size(); ++i)
          if (!convertible(s.loopArgs[i], argTypes[i], source->params[i]))
            error("E304", s.loopArgs[i]->range,
                  std::string(source->name) + " wants " + withArticle(source->params[i]) + " here, not " +
                      withArticle(argTypes[i]));
      }
    }
    s.site = newSite(s.loopRange);
    scopes_.emplace_back();
    s.slot = declare(s.name, element, true, "a loop variable");
    ++loopDepth_;
    block(s.body);
    --loopDepth_;
    scopes_.pop_back();
  }

  Type expr(Expr& e) {
    e.type = exprType(e);
    return e.type;
  }

  Type exprType(Expr& e) {
    switch (e.kind) {
      case Expr::Kind::IntLiteral: return Type::Int;
      case Expr::Kind::FloatLiteral: return Type::Float;
      case Expr::Kind::BoolLiteral: return Type::Bool;
      case Expr::Kind::ToFloat: return Type::Float;
      case Expr::Kind::HelperCall:  // resolved from a Call by the checker itself
      case Expr::Kind::Call: return call(e);
      case Expr::Kind::Variable: return variable(e);
      case Expr::Kind::Index: return index(e);
      case Expr::Kind::Negate: {
        const Type t = expr(*e.args[0]);
        if (t == Type::Error) return t;
        if (!isNumeric(t)) {
          error("E307", e.range, "'-' needs a number, not " + withArticle(t));
          return Type::Error;
        }
        return t;
      }
      case Expr::Kind::Not:
      case Expr::Kind::And:
      case Expr::Kind::Or: {
        bool ok = true;
        for (auto& a : e.args) {
          const Type t = expr(*a);
          if (t != Type::Error && t != Type::Bool) {
            error("E307", a->range,
                  std::string(e.kind == Expr::Kind::Not   ? "'not'"
                              : e.kind == Expr::Kind::And ? "'and'"
                                                          : "'or'") +
                      " needs a bool, not " + withArticle(t));
            ok = false;
          }
        }
        return ok ? Type::Bool : Type::Error;
      }
      case Expr::Kind::Binary: return binary(e);
    }
    return Type::Error;
  }

  Type variable(Expr& e) {
    const Variable* v = lookup(e.name);
    if (!v) {
      if (findBuiltin(e.name) || helperIndex_.count(e.name))
        error("E301", e.range, "'" + e.name + "' is a function: write " + e.name + "(...)");
      else if (current_ >= 0 && std::any_of(program_.params.begin(), program_.params.end(),
                                            [&](const Param& p) { return p.name == e.name; }))
        error("E301", e.range,
              "helper '" + program_.helpers[current_].name + "' cannot see the heuristic's parameter '" + e.name +
                  "': pass it as an argument (a helper sees omega and its own parameters)");
      else
        error("E301", e.range,
              "unknown name '" + e.name + "'" + (hintWanted() ? suggestion(e.name, visibleNames()) : ""));
      return Type::Error;
    }
    e.slot = v->slot;
    const Type t = program_.slotTypes[v->slot];
    if (isArray(t)) {
      error("E310", e.range, "an array is used through its elements: " + e.name + "[i]");
      return Type::Error;
    }
    return t;
  }

  Type index(Expr& e) {
    Expr& base = *e.args[0];
    const Type indexType = expr(*e.args[1]);
    if (base.kind != Expr::Kind::Variable) {
      error("E310", base.range, "only an array variable can be indexed");
      return Type::Error;
    }
    const Variable* v = lookup(base.name);
    if (!v) {
      error("E301", base.range,
            "unknown array '" + base.name + "'" + (hintWanted() ? suggestion(base.name, visibleNames()) : ""));
      return Type::Error;
    }
    base.slot = v->slot;
    const Type t = program_.slotTypes[v->slot];
    base.type = t;
    if (t == Type::Error) return t;
    if (!isArray(t)) {
      error("E310", base.range, "'" + base.name + "' is " + withArticle(t) + ", not an array");
      return Type::Error;
    }
    checkIndex(*e.args[1], indexType, base.name, t);
    e.site = newSite(e.range);
    return elementType(t);
  }

  Type binary(Expr& e) {
    Type left = expr(*e.args[0]);
    Type right = expr(*e.args[1]);
    if (left == Type::Error || right == Type::Error) return Type::Error;
    const bool comparison = e.op == TokenKind::Equal || e.op == TokenKind::NotEqual || e.op == TokenKind::Less ||
                            e.op == TokenKind::LessEqual || e.op == TokenKind::Greater ||
                            e.op == TokenKind::GreaterEqual;
    const bool equality = e.op == TokenKind::Equal || e.op == TokenKind::NotEqual;
    if (isNumeric(left) && isNumeric(right)) {
      if (left != right) {
        promote(left == Type::Int ? e.args[0] : e.args[1]);
        left = right = Type::Float;
      }
      if (e.op == TokenKind::Percent && left != Type::Int) {
        error("E307", e.range, "'%' needs two ints");
        return Type::Error;
      }
      e.operandType = left;
      return comparison ? Type::Bool : left;
    }
    if (equality && left == right && (left == Type::Bool || left == Type::Customer || left == Type::Route)) {
      e.operandType = left;
      return Type::Bool;
    }
    std::string hint;
    if (left == Type::Customer || right == Type::Customer || left == Type::Route || right == Type::Route)
      hint = " (customers and routes are compared with == and !=; int(c) gives the id)";
    error("E307", e.range,
          std::string("cannot apply ") + spelling(e.op) + " to " + withArticle(left) + " and " + withArticle(right) +
              hint);
    return Type::Error;
  }

  Type call(Expr& e) {
    const Builtin* b = findBuiltin(e.name);
    if (!b)
      if (const auto h = helperIndex_.find(e.name); h != helperIndex_.end()) return helperCall(e, h->second);
    std::vector<Type> argTypes;
    for (std::size_t i = 0; i < e.args.size(); ++i) {
      const bool arrayWanted = b && i < b->params.size() && b->params[i].kind == ParamKind::Array;
      argTypes.push_back(arrayWanted ? arrayArgument(*e.args[i]) : expr(*e.args[i]));
    }
    if (!b) {
      const auto& sources = loopSources();
      if (std::any_of(sources.begin(), sources.end(), [&](const LoopSourceInfo& l) { return l.name == e.name; })) {
        error("E302", e.range, "'" + e.name + "(...)' is a loop source: write 'for x in " + e.name + "(...) { ... }'");
        return Type::Error;
      }
      std::vector<std::string_view> names;
      for (int h = 0; h < callableHelpers(); ++h) names.push_back(program_.helpers[h].name);
      for (const auto& x : builtins()) names.push_back(x.name);
      error("E302", e.range, "unknown function '" + e.name + "'" + (hintWanted() ? suggestion(e.name, names) : ""));
      return Type::Error;
    }
    e.builtin = b->id;
    if (argTypes.size() != b->params.size()) {
      error("E303", e.range,
            std::string(b->signature) + " takes " + std::to_string(b->params.size()) + " argument(s), not " +
                std::to_string(argTypes.size()));
      return Type::Error;
    }
    bool ok = true;
    bool anyFloat = false;
    for (std::size_t i = 0; i < argTypes.size(); ++i) {
      const Type have = argTypes[i];
      if (have == Type::Error) {
        ok = false;
        continue;
      }
      const BuiltinParam& p = b->params[i];
      bool fits = false;
      switch (p.kind) {
        case ParamKind::Exact: fits = convertible(e.args[i], have, p.type); break;
        case ParamKind::Number:
          fits = isNumeric(have);
          anyFloat |= have == Type::Float;
          break;
        case ParamKind::Scalar: fits = have != Type::Void && !isArray(have); break;
        case ParamKind::Element: fits = have == Type::Int || have == Type::Float || have == Type::Bool; break;
        case ParamKind::Array: fits = isArray(have); break;
      }
      if (!fits) {
        const std::string want = p.kind == ParamKind::Exact    ? withArticle(p.type)
                                 : p.kind == ParamKind::Number ? "a number"
                                 : p.kind == ParamKind::Array  ? "an array variable"
                                                               : "an int, float or bool";
        std::string hint;
        if (have == Type::Int && p.type == Type::Customer) hint = " (customer(i) converts an id)";
        error("E304", e.args[i]->range,
              std::string("argument ") + std::to_string(i + 1) + " of " + std::string(b->signature) + " is " +
                  withArticle(have) + ", not " + want + hint);
        ok = false;
      }
    }
    if (!ok) return Type::Error;
    switch (b->id) {
      case BuiltinId::Min:
      case BuiltinId::Max:
        if (anyFloat)
          for (std::size_t i = 0; i < 2; ++i)
            if (e.args[i]->type == Type::Int) promote(e.args[i]);
        return anyFloat ? Type::Float : Type::Int;
      case BuiltinId::Abs: return argTypes[0];
      case BuiltinId::ToFloat:
        if (argTypes[0] == Type::Int) promote(e.args[0]);
        return Type::Float;
      case BuiltinId::Array: return arrayOf(argTypes[0]);
      case BuiltinId::RouteArray: return routeArrayOf(argTypes[0]);
      case BuiltinId::Fill: {
        if (e.args[0]->kind != Expr::Kind::Variable) {
          error("E304", e.args[0]->range, "argument 1 of fill(a: array, value) must name an array variable");
          return Type::Error;
        }
        const Type element = elementType(argTypes[0]);
        if (!convertible(e.args[1], argTypes[1], element)) {
          error("E304", e.args[1]->range,
                "argument 2 of fill(a: array, value) is " + withArticle(argTypes[1]) + ", but '" + e.args[0]->name +
                    "' is " + withArticle(argTypes[0]) + ": the value must be " + withArticle(element));
          return Type::Error;
        }
        e.site = newSite(e.range);
        return Type::Void;
      }
      case BuiltinId::Position:
      case BuiltinId::RandomUnselected:
      case BuiltinId::RouteCentroidX:
      case BuiltinId::RouteCentroidY:
      case BuiltinId::RouteOf:
      case BuiltinId::Next:
      case BuiltinId::Prev:
      case BuiltinId::Neighbour:
      case BuiltinId::RandomInt:
      case BuiltinId::Offer:
      case BuiltinId::ToCustomer:
      case BuiltinId::ToRoute: e.site = newSite(e.range); return b->result;
      default: return b->result;
    }
  }

  Program& program_;
  Diagnostics& diagnostics_;
  const SourceFile* file_;
  std::vector<std::map<std::string, Variable>> scopes_;
  int loopDepth_ = 0;
  int current_ = -1;                        // the helper being checked, -1 in the ruin block
  std::map<std::string, int> helperIndex_;  // each helper's first definition
};

}  // namespace

bool check(Program& program, Diagnostics& diagnostics, const SourceFile* file) {
  const std::size_t before = diagnostics.size();
  Checker(program, diagnostics, file).run();
  return diagnostics.size() == before;
}

}  // namespace ails::dsl

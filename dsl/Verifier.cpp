#include "dsl/Verifier.h"

#include "dsl/Builtins.h"

namespace ails::dsl {
namespace {

bool isArrayDeclaration(const Expr& e) {
  return e.kind == Expr::Kind::Call && (e.name == "array" || e.name == "route_array");
}

class Verifier {
 public:
  Verifier(const Program& program, Diagnostics& diagnostics) : program_(program), diagnostics_(diagnostics) {}

  void run() {
    block(program_.body, true);
    if (program_.numArrays > kMaxArrays)
      diagnostics_.error("E402", program_.nameRange,
                         "the heuristic declares " + std::to_string(program_.numArrays) + " arrays; at most " +
                             std::to_string(kMaxArrays) + " are allowed");
    if (static_cast<int>(program_.slotTypes.size()) > kMaxSlots)
      diagnostics_.error("E404", program_.nameRange, "more than " + std::to_string(kMaxSlots) + " variables");
    if (nodes_ > kMaxNodes)
      diagnostics_.error("E403", program_.nameRange,
                         "the heuristic is too large: " + std::to_string(nodes_) +
                             " statements and expressions, at most " + std::to_string(kMaxNodes));
  }

 private:
  void block(const Block& statements, bool topLevel) {
    for (const auto& s : statements) statement(*s, topLevel);
  }

  void statement(const Stmt& s, bool topLevel) {
    ++nodes_;
    const bool declaresArray = s.kind == Stmt::Kind::Let && isArrayDeclaration(*s.value);
    if (declaresArray && !topLevel)
      diagnostics_.error("E401", s.range,
                         "arrays are declared at the top level of the heuristic, not inside a loop or 'if'");
    if (s.value) expr(*s.value, declaresArray);
    if (s.index) expr(*s.index, false);
    for (const auto& a : s.loopArgs) expr(*a, false);
    block(s.body, false);
    block(s.elseBody, false);
  }

  void expr(const Expr& e, bool arrayAllowed) {
    ++nodes_;
    if (isArrayDeclaration(e) && !arrayAllowed)
      diagnostics_.error("E401", e.range, e.name + "(...) is only used as 'let name = " + e.name + "(init)'");
    for (const auto& a : e.args) expr(*a, false);
  }

  const Program& program_;
  Diagnostics& diagnostics_;
  int nodes_ = 0;
};

}  // namespace

bool verify(const Program& program, Diagnostics& diagnostics) {
  const std::size_t before = diagnostics.size();
  Verifier(program, diagnostics).run();
  return diagnostics.size() == before;
}

}  // namespace ails::dsl

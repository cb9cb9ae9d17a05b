#include "dsl/Verifier.h"

#include "dsl/Builtins.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace ails::dsl {
namespace {

bool isArrayDeclaration(const Expr& e) {
  return e.kind == Expr::Kind::Call && (e.name == "array" || e.name == "route_array");
}

class Verifier {
 public:
  Verifier(const Program& program, Diagnostics& diagnostics) : program_(program), diagnostics_(diagnostics) {}

  void run() {
    helpers();
    block(program_.body, true);
    const std::int64_t total = std::min<std::int64_t>(nodes_ + writtenHelperNodes_, kSaturated);
    if (program_.numArrays > kMaxArrays)
      diagnostics_.error("E402", program_.nameRange,
                         "the heuristic declares " + std::to_string(program_.numArrays) + " arrays; at most " +
                             std::to_string(kMaxArrays) + " are allowed");
    if (static_cast<int>(program_.slotTypes.size()) > kMaxSlots)
      diagnostics_.error("E404", program_.nameRange, "more than " + std::to_string(kMaxSlots) + " variables");
    if (total > kMaxNodes)
      diagnostics_.error("E403", program_.nameRange,
                         "the heuristic is too large: " + std::to_string(total) + " statements and expressions" +
                             (program_.helpers.empty() ? "" : " (each helper counted once more at every call)") +
                             ", at most " + std::to_string(kMaxNodes));
  }

 private:
  // Past this a count only says "too large": no sum of counts below it overflows.
  static constexpr std::int64_t kSaturated = std::int64_t{1} << 40;

  void helpers() {
    const auto& all = program_.helpers;
    if (static_cast<int>(all.size()) > kMaxHelpers)
      diagnostics_.error(
          "E405", all[kMaxHelpers].nameRange,
          "more than " + std::to_string(kMaxHelpers) + " helpers (the limit is " + std::to_string(kMaxHelpers) + ")");
    for (const Helper& h : all) {
      if (static_cast<int>(h.params.size()) > kMaxHelperParams)
        diagnostics_.error("E405", h.params[kMaxHelperParams].range,
                           "helper '" + h.name + "' has " + std::to_string(h.params.size()) +
                               " parameters (the limit is " + std::to_string(kMaxHelperParams) + ")");
      nodes_ = 0;
      depth_ = 0;
      inHelper_ = true;
      block(h.body, false);
      inHelper_ = false;
      expandedNodes_.push_back(nodes_);
      depths_.push_back(depth_ + 1);
      writtenHelperNodes_ = std::min(kSaturated, writtenHelperNodes_ + written_);
      written_ = 0;
      if (depth_ + 1 > kMaxHelperDepth)
        diagnostics_.error("E405", h.nameRange,
                           "helper '" + h.name + "' calls helpers nested too deeply (the limit is " +
                               std::to_string(kMaxHelperDepth) + " helpers inside one another, '" + h.name +
                               "' included)");
    }
    nodes_ = 0;
  }

  void block(const Block& statements, bool topLevel) {
    for (const auto& s : statements) statement(*s, topLevel);
  }

  void count(std::int64_t n) {
    nodes_ = std::min(kSaturated, nodes_ + n);
    if (inHelper_) ++written_;
  }

  void statement(const Stmt& s, bool topLevel) {
    count(1);
    const bool declaresArray = s.kind == Stmt::Kind::Let && isArrayDeclaration(*s.value);
    if (declaresArray && !topLevel)
      diagnostics_.error("E401", s.range,
                         inHelper_
                             ? "arrays are declared at the top level of the ruin block, not inside a helper "
                               "(pass one to a parameter such as 'a: array(float)')"
                             : "arrays are declared at the top level of the heuristic, not inside a loop or 'if'");
    if (s.value) expr(*s.value, declaresArray);
    if (s.index) expr(*s.index, false);
    for (const auto& a : s.loopArgs) expr(*a, false);
    block(s.body, false);
    block(s.elseBody, false);
  }

  void expr(const Expr& e, bool arrayAllowed) {
    count(1);
    if (e.kind == Expr::Kind::HelperCall) {
      nodes_ = std::min(kSaturated, nodes_ + expandedNodes_[e.helper]);
      depth_ = std::max(depth_, depths_[e.helper]);
    }
    if (isArrayDeclaration(e) && !arrayAllowed)
      diagnostics_.error("E401", e.range, e.name + "(...) is only used as 'let name = " + e.name + "(init)'");
    for (const auto& a : e.args) expr(*a, false);
  }

  const Program& program_;
  Diagnostics& diagnostics_;
  std::int64_t nodes_ = 0;  // of the code being walked, helpers expanded at their calls
  std::int64_t written_ = 0;
  std::int64_t writtenHelperNodes_ = 0;
  bool inHelper_ = false;
  int depth_ = 0;                            // the deepest helper call chain in the code being walked
  std::vector<std::int64_t> expandedNodes_;  // per helper, its calls expanded
  std::vector<int> depths_;                  // per helper, the chain it starts, itself included
};

}  // namespace

bool verify(const Program& program, Diagnostics& diagnostics) {
  const std::size_t before = diagnostics.size();
  Verifier(program, diagnostics).run();
  return diagnostics.size() == before;
}

}  // namespace ails::dsl

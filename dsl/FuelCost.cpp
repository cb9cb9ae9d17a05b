#include "dsl/FuelCost.h"

#include "dsl/Builtins.h"

namespace ails::dsl {

// Measured with bench/FuelBenchmark.cpp: a unit is about the interpreter's
// time for one plain operation; a built-in costs as many units as it takes.
std::int64_t builtinFuelCost(BuiltinId id) {
  switch (id) {
    case BuiltinId::Dist: return 16;  // a computed distance, or a cache miss in a large matrix
    case BuiltinId::Exp:
    case BuiltinId::Log:
    case BuiltinId::Pow:
    case BuiltinId::Atan2:
    case BuiltinId::Sin:
    case BuiltinId::Cos:
    case BuiltinId::Tan: return 12;  // libm calls
    case BuiltinId::RandomCustomer:
    case BuiltinId::RandomInt:
    case BuiltinId::RandomFloat:
    case BuiltinId::RandomRoute: return 2;
    // Up to 4 draws; the scan after them is charged where it happens (chargesWork).
    case BuiltinId::RandomUnselected: return 8;
    // A runtime call; the work is charged where it happens (chargesWork).
    case BuiltinId::RouteCentroidX:
    case BuiltinId::RouteCentroidY:
    case BuiltinId::Fill: return 4;
    // The pool is sorted by select_best: an offer pays for its share of the
    // sort (log2 of the 4(n+1) pool entries, for n up to about 250,000).
    case BuiltinId::Offer: return 24;
    case BuiltinId::SelectBest: return 4;
    default: return 1;
  }
}

bool chargesWork(BuiltinId id) {
  return id == BuiltinId::Fill || id == BuiltinId::RandomUnselected || id == BuiltinId::RouteCentroidX ||
         id == BuiltinId::RouteCentroidY;
}

namespace {

class Costing {
 public:
  explicit Costing(const std::vector<Helper>& helpers) : helpers_(helpers) {}

  // A helper's call costs its straight-line body too: where the call sits in
  // a loop, the loop's charge pays for it; its loops charge their own iterations.
  std::int64_t exprCost(const Expr& e) const {
    std::int64_t cost = e.kind == Expr::Kind::Call         ? builtinFuelCost(e.builtin)
                        : e.kind == Expr::Kind::HelperCall ? 1 + helpers_[e.helper].fuelCost
                                                           : 1;
    for (const auto& a : e.args) cost += exprCost(*a);
    return cost;
  }

  // The cost of running `s` once, without the iterations of a loop `s` is
  // (they are charged by the loop itself); sets the loop's own charge.
  std::int64_t statementCost(Stmt& s) const {
    std::int64_t cost = 1;
    if (s.index) cost += exprCost(*s.index);
    for (const auto& a : s.loopArgs) cost += exprCost(*a);
    switch (s.kind) {
      case Stmt::Kind::While: {
        const std::int64_t condition = exprCost(*s.value);
        s.fuelCost = 1 + condition + blockCost(s.body);  // the next test of the condition included
        return cost + condition;
      }
      case Stmt::Kind::For: s.fuelCost = 1 + blockCost(s.body); return cost;
      default:
        if (s.value) cost += exprCost(*s.value);
        return cost + blockCost(s.body) + blockCost(s.elseBody);
    }
  }

  std::int64_t blockCost(Block& statements) const {
    std::int64_t cost = 0;
    for (auto& s : statements) cost += statementCost(*s);
    return cost;
  }

 private:
  const std::vector<Helper>& helpers_;
};

// A built-in that charges its work, or a helper that spends fuel, called in e.
bool callSpendsFuel(const Expr& e, const std::vector<Helper>& helpers) {
  if (e.kind == Expr::Kind::HelperCall && helpers[e.helper].spendsFuel) return true;
  if (e.kind == Expr::Kind::Call && chargesWork(e.builtin)) return true;
  for (const auto& a : e.args)
    if (callSpendsFuel(*a, helpers)) return true;
  return false;
}

}  // namespace

bool spendsFuel(const Block& statements, const std::vector<Helper>& helpers) {
  for (const auto& s : statements) {
    if (s->kind == Stmt::Kind::While || s->kind == Stmt::Kind::For || spendsFuel(s->body, helpers) ||
        spendsFuel(s->elseBody, helpers))
      return true;
    if ((s->value && callSpendsFuel(*s->value, helpers)) || (s->index && callSpendsFuel(*s->index, helpers)))
      return true;
  }
  return false;
}

void assignFuelCosts(Program& program) {
  const Costing costing(program.helpers);
  for (Helper& h : program.helpers) {
    h.fuelCost = costing.blockCost(h.body);
    h.spendsFuel = spendsFuel(h.body, program.helpers);
  }
  costing.blockCost(program.body);
}

}  // namespace ails::dsl

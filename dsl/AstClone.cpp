#include "dsl/AstClone.h"

#include "dsl/AggregateFieldCount.h"

namespace ails::dsl {
namespace {

Block cloneBlock(const Block& block);

std::vector<ExprPtr> cloneExprs(const std::vector<ExprPtr>& exprs) {
  std::vector<ExprPtr> copy;
  for (const auto& e : exprs) copy.push_back(cloneExpr(*e));
  return copy;
}

static_assert(aggregateFieldCount<Stmt>() == 16,
              "Stmt gained a field: clone it in cloneStmt and compare it in AstCloneTest");

StmtPtr cloneStmt(const Stmt& s) {
  auto copy = std::make_unique<Stmt>();
  copy->kind = s.kind;
  copy->range = s.range;
  copy->name = s.name;
  copy->nameRange = s.nameRange;
  copy->op = s.op;
  if (s.value) copy->value = cloneExpr(*s.value);
  if (s.index) copy->index = cloneExpr(*s.index);
  copy->body = cloneBlock(s.body);
  copy->elseBody = cloneBlock(s.elseBody);
  copy->loopFunction = s.loopFunction;
  copy->loopArgs = cloneExprs(s.loopArgs);
  copy->loopRange = s.loopRange;
  copy->slot = s.slot;
  copy->site = s.site;
  copy->loopSource = s.loopSource;
  copy->fuelCost = s.fuelCost;
  return copy;
}

Block cloneBlock(const Block& block) {
  Block copy;
  for (const auto& s : block) copy.push_back(cloneStmt(*s));
  return copy;
}

}  // namespace

static_assert(aggregateFieldCount<Expr>() == 15,
              "Expr gained a field: clone it in cloneExpr and compare it in AstCloneTest");

ExprPtr cloneExpr(const Expr& e) {
  auto copy = std::make_unique<Expr>();
  copy->kind = e.kind;
  copy->range = e.range;
  copy->intValue = e.intValue;
  copy->floatValue = e.floatValue;
  copy->boolValue = e.boolValue;
  copy->name = e.name;
  copy->op = e.op;
  copy->args = cloneExprs(e.args);
  copy->height = e.height;
  copy->type = e.type;
  copy->operandType = e.operandType;
  copy->slot = e.slot;
  copy->builtin = e.builtin;
  copy->helper = e.helper;
  copy->site = e.site;
  return copy;
}

// Param is copyable, so its copy cannot miss a field; AstCloneTest compares it.
static_assert(aggregateFieldCount<Helper>() == 10,
              "Helper gained a field: clone it in cloneHelper and compare it in AstCloneTest");

namespace {

Helper cloneHelper(const Helper& h) {
  Helper copy;
  copy.name = h.name;
  copy.nameRange = h.nameRange;
  copy.params = h.params;
  copy.result = h.result;
  copy.resultRange = h.resultRange;
  copy.body = cloneBlock(h.body);
  copy.endRange = h.endRange;
  copy.resultSlot = h.resultSlot;
  copy.fuelCost = h.fuelCost;
  copy.spendsFuel = h.spendsFuel;
  return copy;
}

}  // namespace

static_assert(aggregateFieldCount<Program>() == 9,
              "Program gained a field: clone it in cloneProgram and compare it in AstCloneTest");

Program cloneProgram(const Program& program) {
  Program copy;
  copy.name = program.name;
  copy.nameRange = program.nameRange;
  copy.params = program.params;
  for (const Helper& h : program.helpers) copy.helpers.push_back(cloneHelper(h));
  copy.body = cloneBlock(program.body);
  copy.slotTypes = program.slotTypes;
  copy.sites = program.sites;
  copy.numArrays = program.numArrays;
  copy.arrayIndexOfSlot = program.arrayIndexOfSlot;
  return copy;
}

}  // namespace ails::dsl

#include "dsl/AggregateFieldCount.h"
#include "dsl/AstClone.h"
#include "dsl/Builtins.h"
#include "dsl/Formatter.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace dsl;

// Field-by-field comparisons, guarded like the clone code so that a new field must be compared too.
static_assert(aggregateFieldCount<SourceRange>() == 2, "SourceRange gained a field: compare it in expectSameRange");
static_assert(aggregateFieldCount<Expr>() == 15, "Expr gained a field: compare it in expectSameExpr");
static_assert(aggregateFieldCount<Stmt>() == 16, "Stmt gained a field: compare it in expectSameStmt");
static_assert(aggregateFieldCount<Param>() == 5, "Param gained a field: compare it in expectSameParam");
static_assert(aggregateFieldCount<HelperParam>() == 4, "HelperParam gained a field: compare it in expectSameHelper");
static_assert(aggregateFieldCount<Helper>() == 10, "Helper gained a field: compare it in expectSameHelper");
static_assert(aggregateFieldCount<Program>() == 9, "Program gained a field: compare it in expectSameProgram");

void expectSameRange(const SourceRange& a, const SourceRange& b) {
  EXPECT_EQ(a.begin, b.begin);
  EXPECT_EQ(a.end, b.end);
}

void expectSameRanges(const std::vector<SourceRange>& a, const std::vector<SourceRange>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) expectSameRange(a[i], b[i]);
}

void expectSameExpr(const Expr& a, const Expr& b);

void expectSameExprs(const std::vector<ExprPtr>& a, const std::vector<ExprPtr>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) expectSameExpr(*a[i], *b[i]);
}

void expectSameExpr(const Expr& a, const Expr& b) {
  EXPECT_NE(&a, &b);
  EXPECT_EQ(a.kind, b.kind);
  expectSameRange(a.range, b.range);
  EXPECT_EQ(a.intValue, b.intValue);
  EXPECT_EQ(a.floatValue, b.floatValue);
  EXPECT_EQ(a.boolValue, b.boolValue);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.op, b.op);
  expectSameExprs(a.args, b.args);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.operandType, b.operandType);
  EXPECT_EQ(a.slot, b.slot);
  EXPECT_EQ(a.builtin, b.builtin);
  EXPECT_EQ(a.helper, b.helper);
  EXPECT_EQ(a.site, b.site);
}

void expectSameOptionalExpr(const ExprPtr& a, const ExprPtr& b) {
  ASSERT_EQ(a == nullptr, b == nullptr);
  if (a) expectSameExpr(*a, *b);
}

void expectSameBlock(const Block& a, const Block& b);

void expectSameStmt(const Stmt& a, const Stmt& b) {
  EXPECT_NE(&a, &b);
  EXPECT_EQ(a.kind, b.kind);
  expectSameRange(a.range, b.range);
  EXPECT_EQ(a.name, b.name);
  expectSameRange(a.nameRange, b.nameRange);
  EXPECT_EQ(a.op, b.op);
  expectSameOptionalExpr(a.value, b.value);
  expectSameOptionalExpr(a.index, b.index);
  expectSameBlock(a.body, b.body);
  expectSameBlock(a.elseBody, b.elseBody);
  EXPECT_EQ(a.loopFunction, b.loopFunction);
  expectSameExprs(a.loopArgs, b.loopArgs);
  expectSameRange(a.loopRange, b.loopRange);
  EXPECT_EQ(a.slot, b.slot);
  EXPECT_EQ(a.site, b.site);
  EXPECT_EQ(a.loopSource, b.loopSource);
  EXPECT_EQ(a.fuelCost, b.fuelCost);
}

void expectSameBlock(const Block& a, const Block& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) expectSameStmt(*a[i], *b[i]);
}

void expectSameParam(const Param& a, const Param& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.defaultValue, b.defaultValue);
  expectSameRange(a.range, b.range);
  EXPECT_EQ(a.slot, b.slot);
}

void expectSameHelper(const Helper& a, const Helper& b) {
  EXPECT_EQ(a.name, b.name);
  expectSameRange(a.nameRange, b.nameRange);
  ASSERT_EQ(a.params.size(), b.params.size());
  for (std::size_t i = 0; i < a.params.size(); ++i) {
    EXPECT_EQ(a.params[i].name, b.params[i].name);
    EXPECT_EQ(a.params[i].type, b.params[i].type);
    expectSameRange(a.params[i].range, b.params[i].range);
    EXPECT_EQ(a.params[i].slot, b.params[i].slot);
  }
  EXPECT_EQ(a.result, b.result);
  expectSameRange(a.resultRange, b.resultRange);
  expectSameBlock(a.body, b.body);
  expectSameRange(a.endRange, b.endRange);
  EXPECT_EQ(a.resultSlot, b.resultSlot);
  EXPECT_EQ(a.fuelCost, b.fuelCost);
  EXPECT_EQ(a.spendsFuel, b.spendsFuel);
}

void expectSameProgram(const Program& a, const Program& b) {
  EXPECT_EQ(a.name, b.name);
  expectSameRange(a.nameRange, b.nameRange);
  ASSERT_EQ(a.params.size(), b.params.size());
  for (std::size_t i = 0; i < a.params.size(); ++i) expectSameParam(a.params[i], b.params[i]);
  ASSERT_EQ(a.helpers.size(), b.helpers.size());
  for (std::size_t i = 0; i < a.helpers.size(); ++i) expectSameHelper(a.helpers[i], b.helpers[i]);
  expectSameBlock(a.body, b.body);
  EXPECT_EQ(a.slotTypes, b.slotTypes);
  expectSameRanges(a.sites, b.sites);
  EXPECT_EQ(a.numArrays, b.numArrays);
  EXPECT_EQ(a.arrayIndexOfSlot, b.arrayIndexOfSlot);
}

// Every field away from its default, so that a field the clone skips shows.
ExprPtr handSetExpr(int children) {
  auto e = std::make_unique<Expr>();
  e->kind = Expr::Kind::Call;
  e->range = {3, 17};
  e->intValue = -42;
  e->floatValue = 2.5;
  e->boolValue = true;
  e->name = "dist";
  e->op = TokenKind::Percent;
  for (int i = 0; i < children; ++i) e->args.push_back(handSetExpr(children - 1));
  e->height = children + 1;
  e->type = Type::Float;
  e->operandType = Type::Int;
  e->slot = 6;
  e->builtin = BuiltinId::Dist;
  e->helper = 4;
  e->site = 2;
  return e;
}

StmtPtr handSetStmt(int depth) {
  auto s = std::make_unique<Stmt>();
  s->kind = Stmt::Kind::For;
  s->range = {20, 90};
  s->name = "c";
  s->nameRange = {24, 25};
  s->op = TokenKind::PlusAssign;
  s->value = handSetExpr(1);
  s->index = handSetExpr(2);
  if (depth > 0) {
    s->body.push_back(handSetStmt(depth - 1));
    s->elseBody.push_back(handSetStmt(depth - 1));
  }
  s->loopFunction = "range";
  s->loopArgs.push_back(handSetExpr(0));
  s->loopArgs.push_back(handSetExpr(1));
  s->loopRange = {29, 40};
  s->slot = 3;
  s->site = 1;
  s->fuelCost = 17;
  s->loopSource = LoopSource::Range;
  return s;
}

TEST(AstClone, CopiesEveryFieldOfAHandSetTree) {
  Program p;
  p.name = "hand_set";
  p.nameRange = {5, 13};
  p.params.push_back({"step", Type::Float, ParamValue::ofFloat(2.5), {14, 32}, 1});
  p.params.push_back({"rounds", Type::Int, ParamValue::ofInt(7), {34, 50}, 2});
  Helper h;
  h.name = "grow";
  h.nameRange = {1, 5};
  h.params.push_back({"c", Type::Customer, {6, 17}, 4});
  h.result = Type::Float;
  h.resultRange = {20, 25};
  h.body.push_back(handSetStmt(1));
  h.endRange = {40, 41};
  h.resultSlot = 5;
  h.fuelCost = 33;
  h.spendsFuel = true;
  p.helpers.push_back(std::move(h));
  p.body.push_back(handSetStmt(2));
  p.body.push_back(handSetStmt(0));
  p.slotTypes = {Type::Int, Type::Float, Type::Int, Type::FloatArray};
  p.sites = {{60, 70}, {71, 80}};
  p.numArrays = 1;
  p.arrayIndexOfSlot = {-1, -1, -1, 0};

  expectSameProgram(p, cloneProgram(p));
}

TEST(AstClone, CopiesACheckedProgramOfEveryConstruct) {
  const std::string source = R"rh(
fn farther(a: customer, b: customer, scores: array(float)) -> customer {
    if scores[a] > scores[b] {
        return a
    }
    for c in neighbours(a) {
        scores[c] += 1
    }
    return b
}

fn mark(c: customer, scores: array(float)) {
    scores[c] = dist(farther(c, depot(), scores), c)
}

ruin every_construct(limit: int = 3, weight: float = -1.5) {
    let scores = array(0.0)
    let total = 0.0
    let n = 0
    total = 1
    total += weight * 2
    for c in customers() {
        if selected(c) or not is_depot(c) and c != depot() {
            continue
        } else if dist(depot(), c) > 10.0 {
            scores[c] -= -total
        } else {
            scores[c] = exp(-float(n % 4)) / (1 + total)
        }
        n += 1
        mark(c, scores)
    }
    let centre = random_customer()
    for c in neighbours(centre) {
        offer(c, scores[c])
        if n >= limit {
            break
        }
    }
    for c in route_customers(route_of(centre)) {
        select(c)
    }
    for i in range(0, omega) {
        let more = true
        while more and count() < omega {
            more = false
            select(random_customer())
        }
    }
    select_best(omega - count())
    if count() >= omega {
        return
    }
}
)rh";
  std::string errors;
  const auto checked = compileText(source, &errors);
  ASSERT_TRUE(checked) << errors;

  const Program copy = cloneProgram(checked->program);
  expectSameProgram(checked->program, copy);
  EXPECT_EQ(format(copy), checked->canonical);
}

TEST(AstClone, CopiesAnExpressionTree) {
  const ExprPtr e = handSetExpr(3);
  expectSameExpr(*e, *cloneExpr(*e));
}

}  // namespace
}  // namespace ails::test

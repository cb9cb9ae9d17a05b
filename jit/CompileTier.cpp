#include "jit/CompileTier.h"

#include <algorithm>

namespace ails::jit {
namespace {

int exprNodes(const dsl::Expr& e) {
  int nodes = 1;
  for (const auto& a : e.args) nodes += exprNodes(*a);
  return nodes;
}

void measure(const dsl::Block& statements, int depth, CompilePlan& plan) {
  for (const auto& s : statements) {
    const bool loop = s->kind == dsl::Stmt::Kind::While || s->kind == dsl::Stmt::Kind::For;
    plan.nodes += 1 + (s->value ? exprNodes(*s->value) : 0) + (s->index ? exprNodes(*s->index) : 0);
    for (const auto& a : s->loopArgs) plan.nodes += exprNodes(*a);
    plan.loops += loop;
    plan.loopDepth = std::max(plan.loopDepth, depth + loop);
    measure(s->body, depth + loop, plan);
    measure(s->elseBody, depth, plan);
  }
}

}  // namespace

CompilePlan planCompile(const dsl::Program& program) {
  CompilePlan plan;
  measure(program.body, 0, plan);
  if (plan.nodes <= kMaxOptimisedNodes && plan.loops <= kMaxOptimisedLoops)
    plan.tier = CompileTier::Optimised;
  else
    plan.tier = plan.nodes <= kMaxCompiledNodes ? CompileTier::Fast : CompileTier::Interpreted;
  return plan;
}

const char* tierName(CompileTier tier) {
  switch (tier) {
    case CompileTier::Optimised: return "optimised";
    case CompileTier::Fast: return "fast";
    case CompileTier::Interpreted: return "interpreter";
  }
  return "?";
}

}  // namespace ails::jit

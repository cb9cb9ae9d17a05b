#include "jit/CompileTier.h"

#include <algorithm>

namespace ails::jit {
namespace {

void measure(const dsl::Block& statements, const dsl::Program& program, int depth, CompilePlan& plan);

// A helper's body is compiled in place of each call: it counts at each one.
void measure(const dsl::Expr& e, const dsl::Program& program, int depth, CompilePlan& plan) {
  ++plan.nodes;
  if (e.kind == dsl::Expr::Kind::HelperCall) measure(program.helpers[e.helper].body, program, depth, plan);
  for (const auto& a : e.args) measure(*a, program, depth, plan);
}

void measure(const dsl::Block& statements, const dsl::Program& program, int depth, CompilePlan& plan) {
  for (const auto& s : statements) {
    const bool loop = s->kind == dsl::Stmt::Kind::While || s->kind == dsl::Stmt::Kind::For;
    ++plan.nodes;
    if (s->value) measure(*s->value, program, depth, plan);
    if (s->index) measure(*s->index, program, depth, plan);
    for (const auto& a : s->loopArgs) measure(*a, program, depth, plan);
    plan.loops += loop;
    plan.loopDepth = std::max(plan.loopDepth, depth + loop);
    measure(s->body, program, depth + loop, plan);
    measure(s->elseBody, program, depth, plan);
  }
}

}  // namespace

CompilePlan planCompile(const dsl::Program& program) {
  CompilePlan plan;
  measure(program.body, program, 0, plan);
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

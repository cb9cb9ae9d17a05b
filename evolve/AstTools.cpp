#include "evolve/AstTools.h"

namespace ails::evolve {
using dsl::Block;
using dsl::Expr;
using dsl::ExprPtr;
using dsl::Stmt;
using dsl::Type;

namespace {

Type loopVariableType(dsl::LoopSource source) { return source == dsl::LoopSource::Range ? Type::Int : Type::Customer; }

class SiteCollector {
 public:
  explicit SiteCollector(TreeSites& out) : out_(out) {}

  void program(dsl::Program& p) {
    scope_.push_back({"omega", Type::Int, false});
    for (auto& h : p.helpers) {
      helper_ = &h;
      for (const auto& param : h.params) scope_.push_back({param.name, param.type, !dsl::isArray(param.type)});
      block(h.body, false);
      scope_.resize(1);
    }
    helper_ = nullptr;
    for (const auto& param : p.params) scope_.push_back({param.name, param.type, false});
    block(p.body, false);
  }

 private:
  void expr(ExprPtr& e) {
    // Promotions are the checker's: the site is the promoted operand.
    if (e->kind == Expr::Kind::ToFloat) {
      expr(e->args[0]);
      return;
    }
    if (!dsl::isArray(e->type) && e->type != Type::Void) out_.exprs.push_back({&e, e->type, scope_, helper_});
    for (auto& a : e->args) expr(a);
  }

  void block(Block& b, bool inLoop) {
    const std::size_t mark = scope_.size();
    for (auto& s : b) statement(*s, inLoop);
    out_.blocks.push_back({&b, scope_, inLoop, helper_});
    scope_.resize(mark);
  }

  void statement(Stmt& s, bool inLoop) {
    switch (s.kind) {
      case Stmt::Kind::Let:
        expr(s.value);
        scope_.push_back({s.name, s.value->type, !dsl::isArray(s.value->type)});
        break;
      case Stmt::Kind::Assign:
      case Stmt::Kind::Call: expr(s.value); break;
      case Stmt::Kind::IndexAssign:
        expr(s.index);
        expr(s.value);
        break;
      case Stmt::Kind::If:
        expr(s.value);
        block(s.body, inLoop);
        block(s.elseBody, inLoop);
        break;
      case Stmt::Kind::While:
        expr(s.value);
        block(s.body, true);
        break;
      case Stmt::Kind::For: {
        for (auto& a : s.loopArgs) expr(a);
        scope_.push_back({s.name, loopVariableType(s.loopSource), false});
        block(s.body, true);
        scope_.pop_back();
        break;
      }
      case Stmt::Kind::Return:
        if (s.value) expr(s.value);
        break;
      case Stmt::Kind::Break:
      case Stmt::Kind::Continue: break;
    }
  }

  TreeSites& out_;
  std::vector<ScopedVar> scope_;
  const dsl::Helper* helper_ = nullptr;
};

}  // namespace

TreeSites collectSites(dsl::Program& program) {
  TreeSites sites;
  SiteCollector(sites).program(program);
  return sites;
}

}  // namespace ails::evolve

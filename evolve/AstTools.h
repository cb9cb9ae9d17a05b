#pragma once
// Editing a checked syntax tree for the offline generator: the places where
// an expression can be replaced, together with the variables in scope there.
// The edited tree is printed (dsl::format) and checked again from its text, so
// an edit never has to keep the checker's annotations right.

#include "dsl/Ast.h"

#include <string>
#include <vector>

namespace ails::evolve {

struct ScopedVar {
  std::string name;
  dsl::Type type;
  bool assignable;  // lets are; omega, parameters and loop variables are not
};

// An expression in the tree, its type, and what is in scope where it stands.
struct ExprSite {
  dsl::ExprPtr* slot;
  dsl::Type type;
  std::vector<ScopedVar> scope;
};

// A block in the tree and what is in scope at its end.
struct BlockSite {
  dsl::Block* block;
  std::vector<ScopedVar> scope;
  bool inLoop;
};

struct TreeSites {
  std::vector<ExprSite> exprs;
  std::vector<BlockSite> blocks;
};

// Every expression (conditions, values, arguments, loop arguments) and every
// block of `program`, in source order. Pointers stay valid while the tree is
// not edited elsewhere.
TreeSites collectSites(dsl::Program& program);

}  // namespace ails::evolve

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
  bool assignable;  // lets and helpers' scalar parameters are; omega, the heuristic's parameters and loop variables are
                    // not
};

// An expression in the tree, its type, and what is in scope where it stands.
struct ExprSite {
  dsl::ExprPtr* slot;
  dsl::Type type;
  std::vector<ScopedVar> scope;
  const dsl::Helper* helper;  // the helper it is in; null in the ruin block
};

// A block in the tree and what is in scope at its end.
struct BlockSite {
  dsl::Block* block;
  std::vector<ScopedVar> scope;
  bool inLoop;
  const dsl::Helper* helper;  // the helper it is in; null in the ruin block
};

struct TreeSites {
  std::vector<ExprSite> exprs;
  std::vector<BlockSite> blocks;
};

// Every expression (conditions, values, arguments, loop arguments) and every
// block of `program`, helpers' bodies included, in source order. A helper's
// scope is omega and its own parameters (an array parameter as an array, not
// assignable); the heuristic's parameters are not in it. Pointers stay valid
// while the tree is not edited elsewhere.
TreeSites collectSites(dsl::Program& program);

}  // namespace ails::evolve

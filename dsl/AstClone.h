#pragma once
// Deep copies of syntax trees, checker annotations included.

#include "dsl/Ast.h"

namespace ails::dsl {

ExprPtr cloneExpr(const Expr& e);
Program cloneProgram(const Program& program);

}  // namespace ails::dsl

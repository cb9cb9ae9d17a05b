#pragma once
// The syntax tree of a .rh program. The parser fills the syntactic fields; the
// checker resolves names into slots and built-ins, sets every expression's
// type, makes int-to-float promotions explicit (Kind::ToFloat) and numbers the
// runtime checks (sites), so that both back ends see one fully typed tree.

#include "dsl/ParamValue.h"
#include "dsl/Source.h"
#include "dsl/Token.h"
#include "dsl/Types.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ails::dsl {

enum class BuiltinId : std::uint8_t;

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
  enum class Kind {
    IntLiteral,
    FloatLiteral,
    BoolLiteral,
    Variable,
    Call,
    Index,
    Negate,
    Not,
    Binary,
    And,
    Or,
    ToFloat,
    HelperCall  // a call of a helper function (the parser writes Call; the checker resolves it)
  };
  Kind kind;
  SourceRange range;
  std::int64_t intValue = 0;
  double floatValue = 0.0;
  bool boolValue = false;
  std::string name;               // Variable, Call, HelperCall
  TokenKind op = TokenKind::End;  // Binary: + - * / % == != < <= > >=
  std::vector<ExprPtr> args;      // Call, HelperCall arguments; Index: {array, index}; operands
  int height = 1;                 // of this subtree, bounded by the parser

  // Set by the checker.
  Type type = Type::Error;
  Type operandType = Type::Error;  // Binary: the type both operands have
  int slot = -1;                   // Variable
  BuiltinId builtin{};             // Call
  int helper = -1;                 // HelperCall: an index into Program::helpers
  int site = -1;                   // runtime check, an index into Program::sites
};

struct Stmt;
using StmtPtr = std::unique_ptr<Stmt>;
using Block = std::vector<StmtPtr>;

enum class LoopSource : std::uint8_t { Neighbours, Customers, RouteCustomers, Range };

struct Stmt {
  enum class Kind { Let, Assign, IndexAssign, Call, If, While, For, Break, Continue, Return };
  Kind kind;
  SourceRange range;
  std::string name;  // Let, Assign, IndexAssign, For: the variable
  SourceRange nameRange;
  TokenKind op = TokenKind::Assign;  // Assign, IndexAssign: = += -= *= /=
  ExprPtr value;                     // Let, Assign, IndexAssign: the right side; Call: the call; If, While: the
                                     // condition; Return: the helper's result, or null
  ExprPtr index;                     // IndexAssign
  Block body;                        // If (then), While, For
  Block elseBody;                    // If
  std::string loopFunction;          // For: neighbours, customers, route_customers, range
  std::vector<ExprPtr> loopArgs;     // For
  SourceRange loopRange;

  // Set by the checker.
  int slot = -1;  // Let, Assign, IndexAssign (the array), For (the loop variable)
  int site = -1;  // For, While: fuel; IndexAssign: index check
  LoopSource loopSource{};
  std::int64_t fuelCost = 0;  // For, While: the charge of one iteration (FuelCost.h)
};

struct Param {
  std::string name;
  Type type = Type::Error;
  ParamValue defaultValue;  // as its type says: ParamValue::ofInt or ofFloat
  SourceRange range;
  int slot = -1;
};

// A helper's parameter: a local of the helper, assigned the argument at each
// call; an array parameter names the caller's array (by reference).
struct HelperParam {
  std::string name;
  Type type = Type::Error;
  SourceRange range;
  int slot = -1;
};

// `fn name(p: type, ...) -> type { ... }`, defined before the ruin block and
// called only after its definition, so that no helper is ever running twice
// at once: its parameters and locals are slots of the program like any other,
// and both back ends run its body in place of each call.
struct Helper {
  std::string name;
  SourceRange nameRange;
  std::vector<HelperParam> params;
  Type result = Type::Void;  // Void: no '-> type'
  SourceRange resultRange;
  Block body;
  SourceRange endRange;  // the closing '}'

  // Set by the checker.
  int resultSlot = -1;  // where `return value` puts the value; -1 without a result
  // Set by assignFuelCosts (FuelCost.h).
  std::int64_t fuelCost = 0;  // the straight-line cost of one run of the body
  bool spendsFuel = false;    // the body may charge fuel (FuelCost.h, spendsFuel)
};

struct Program {
  std::string name;
  SourceRange nameRange;
  std::vector<Param> params;
  std::vector<Helper> helpers;  // in definition order
  Block body;

  // Set by the checker.
  std::vector<Type> slotTypes;        // slot 0 is omega, then the params, then helpers' and ruin locals
  std::vector<SourceRange> sites;     // where each runtime check is
  int numArrays = 0;                  // array variables get array indices in declaration order
  std::vector<int> arrayIndexOfSlot;  // -1 for non-array slots and array parameters of helpers
};

}  // namespace ails::dsl

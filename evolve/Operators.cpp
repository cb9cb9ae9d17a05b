#include "evolve/Operators.h"

namespace ails::evolve {

const char* operatorName(Operator op) {
  switch (op) {
    case Operator::O1: return "O1";
    case Operator::O2: return "O2";
    case Operator::O3: return "O3";
    case Operator::O4: return "O4";
  }
  return "?";
}

std::optional<Operator> parseOperator(const std::string& name) {
  for (Operator op : {Operator::O1, Operator::O2, Operator::O3, Operator::O4})
    if (name == operatorName(op)) return op;
  return std::nullopt;
}

bool usesSeveralParents(Operator op) { return op == Operator::O1 || op == Operator::O2; }

}  // namespace ails::evolve

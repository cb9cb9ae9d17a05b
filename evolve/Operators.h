#pragma once
// The paper's four evolution operators (EoH's E1, E2, M1, M2).

#include <optional>
#include <string>

namespace ails::evolve {

enum class Operator { O1, O2, O3, O4 };

const char* operatorName(Operator op);  // "O1".."O4"
std::optional<Operator> parseOperator(const std::string& name);
// How many parents an operator shows: O1 and O2 several, O3 and O4 one.
bool usesSeveralParents(Operator op);

}  // namespace ails::evolve

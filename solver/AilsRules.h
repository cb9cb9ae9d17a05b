#pragma once
// The rules of AilsParams by name, for `--rule NAME=VALUE` on the command lines
// and the ablations of docs/AILS-II-DIFFERENCES.md.

#include "solver/AilsParams.h"

#include <functional>
#include <string>
#include <vector>

namespace ails::solver {

struct RuleDescription {
  std::string name;
  std::vector<std::string> values;  // in the order of the rule's enum
  std::string meaning;
  std::function<int(const AilsParams&)> get;  // index into values
  std::function<void(AilsParams&, int)> set;
};

const std::vector<RuleDescription>& ruleDescriptions();
// Sets one rule from "name=value"; throws InputError naming the rule or value and the choices.
void setRule(AilsParams& params, const std::string& assignment);
// "name=value" for every rule as `params` has it.
std::vector<std::string> ruleSettings(const AilsParams& params);

}  // namespace ails::solver

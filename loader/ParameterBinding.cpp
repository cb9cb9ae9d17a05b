#include "loader/ParameterBinding.h"

#include "dsl/ParamLiteral.h"
#include "solver/InputError.h"

namespace ails::loader {

std::vector<dsl::ParamValue> bindParameters(const dsl::Program& program, const std::vector<std::string>& assignments,
                                            const std::string& context) {
  std::vector<dsl::ParamValue> values;
  for (const auto& p : program.params) values.push_back(p.defaultValue);
  for (const auto& assignment : assignments) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos)
      throw solver::InputError(context + ": parameter setting '" + assignment + "' is not name=value");
    const std::string name = assignment.substr(0, eq);
    const std::string text = assignment.substr(eq + 1);
    std::size_t index = 0;
    while (index < program.params.size() && program.params[index].name != name) ++index;
    if (index == program.params.size()) {
      std::string known;
      for (const auto& p : program.params) known += (known.empty() ? "" : ", ") + p.name;
      throw solver::InputError(context + ": '" + program.name + "' has no parameter '" + name +
                               "' (it has: " + (known.empty() ? "none" : known) + ")");
    }
    const dsl::Type type = program.params[index].type;
    std::string problem;
    const auto value = dsl::parseParamValue(text, type, problem);
    if (!value)
      throw solver::InputError(context + ": parameter " + name + " is " + dsl::withArticle(type) + ": '" + text +
                               "' is " + problem);
    values[index] = *value;
  }
  return values;
}

}  // namespace ails::loader

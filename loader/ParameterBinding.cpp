#include "loader/ParameterBinding.h"

#include "solver/InputError.h"

#include <cmath>
#include <cstdlib>

namespace ails::loader {

std::vector<double> bindParameters(const dsl::Program& program, const std::vector<std::string>& assignments,
                                   const std::string& context) {
  std::vector<double> values;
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
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v))
      throw solver::InputError(context + ": parameter " + name + " = '" + text + "' is not a number");
    if (program.params[index].type == dsl::Type::Int && (v != std::floor(v) || std::fabs(v) > 9.0e15))
      throw solver::InputError(context + ": parameter " + name + " is an int, not '" + text + "'");
    values[index] = v;
  }
  return values;
}

}  // namespace ails::loader

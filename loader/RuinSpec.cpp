#include "loader/RuinSpec.h"

#include <sstream>

namespace ails::loader {

bool isDslRuin(const std::string& value) {
  const auto colon = value.find(".rh:");
  return colon != std::string::npos || (value.size() > 3 && value.compare(value.size() - 3, 3, ".rh") == 0);
}

RuinSpec parseRuinSpec(const std::string& value) {
  RuinSpec spec;
  const auto colon = value.find(".rh:");
  if (colon == std::string::npos) {
    spec.path = value;
    return spec;
  }
  spec.path = value.substr(0, colon + 3);
  std::stringstream settings(value.substr(colon + 4));
  for (std::string item; std::getline(settings, item, ',');)
    if (!item.empty()) spec.assignments.push_back(item);
  return spec;
}

}  // namespace ails::loader

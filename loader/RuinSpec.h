#pragma once
// The text of a `--ruin` value that names a .rh file: a path, optionally
// followed by parameter settings ("en.rh:step=10,other=1").

#include <string>
#include <vector>

namespace ails::loader {

struct RuinSpec {
  std::string path;
  std::vector<std::string> assignments;  // name=value
};

bool isDslRuin(const std::string& value);  // a path ending in .rh, with or without settings
RuinSpec parseRuinSpec(const std::string& value);

}  // namespace ails::loader

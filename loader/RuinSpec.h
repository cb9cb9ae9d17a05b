#pragma once
// The text of a `--ruin` value that names a .rh file: PATH.rh, optionally
// followed by parameter settings ("en.rh:step=10,other=1"). A path may itself
// hold ".rh:" (a folder "d.rh:x"), so the settings start only at the last
// ".rh:" whose rest reads as name=value[,...], and a value that is an
// existing file is that file.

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

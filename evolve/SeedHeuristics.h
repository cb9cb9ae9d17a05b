#pragma once
// The heuristics evolution starts from by default, built in: the paper's seed
// (heuristics/ails2_seed.rh, AILS-II's two ruin heuristics in one function)
// and each of the two alone (concentric.rh, sequential.rh).

#include <string>
#include <vector>

namespace ails::evolve {

struct NamedSource {
  std::string name;
  std::string text;
};

std::vector<NamedSource> builtinSeeds();

}  // namespace ails::evolve

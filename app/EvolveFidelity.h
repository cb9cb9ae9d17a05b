#pragma once
// `ails evolve fidelity VALIDATED [OTHER...]`: how well a training budget
// ranks heuristics as the validation does. The Spearman correlation between
// training fitness and validated mean gap, over the candidates the validation
// ran on every block (validate with --alpha 0 so that all do), for the
// validated archive's own training budget and for each other archive's: a
// replay of the same run at another budget (`--replay --iterations-per-
// customer ...`), whose candidates are matched by generation, slot and text.

#include "evolve/Archive.h"

#include <string>
#include <vector>

namespace ails::app {

// Throws InputError when `validated` has no stored validation or too few candidates ran every block.
std::string fidelityReport(const evolve::Archive& validated, const std::vector<std::string>& others);

}  // namespace ails::app

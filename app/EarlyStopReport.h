#pragma once
// The "Early stopping" section of `ails evolve report`: the run's rule and
// what it stopped; and, for a run that evaluated every candidate in full,
// the false-stop rate and saving other rules would have had (see
// evolve/StopRuleSimulation.h), the grid of them with `sweep`.

#include "evolve/Archive.h"

#include <string>

namespace ails::app {

std::string earlyStopSection(const evolve::Archive& archive, bool sweep);

}  // namespace ails::app

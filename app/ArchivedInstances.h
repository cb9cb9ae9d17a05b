#pragma once
// An archive names its training instances by paths relative to the instances
// folder (X/X-n101-k25.vrp), never by where they were on the machine that made
// it, so that a clone elsewhere replays and resumes the run with its own
// --instances-dir. In memory the paths are resolved.

#include "evolve/EvolveConfig.h"

#include <string>
#include <vector>

namespace ails::app {

// The named instances (names or .vrp paths) of `instancesDir` with their best-known costs. Throws InputError.
std::vector<evolve::TrainingInstance> namedInstances(const std::vector<std::string>& names,
                                                     const std::string& instancesDir);
// The configuration as the archive stores it: paths under `instancesDir` made relative to it.
evolve::EvolveConfig forArchive(evolve::EvolveConfig config, const std::string& instancesDir);
// Paths relative to `instancesDir` (or absolute, as older archives have them) made usable
// here: an absolute path that is not there is looked up by the instance's name. Throws InputError.
void resolveInstances(evolve::EvolveConfig& config, const std::string& instancesDir);

}  // namespace ails::app

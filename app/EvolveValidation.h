#pragma once
// `ails evolve validate ARCHIVE` (also run at the end of `ails evolve` unless
// --no-validate): the options, the run, and the "Validation" section that
// `report` prints.

#include "evolve/Archive.h"
#include "evolve/Validation.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ails::app {

struct ValidateArgs {
  int top = 5;
  std::string protocol = "VAL10";
  std::vector<std::string> instances;  // instead of the protocol's
  std::vector<std::uint64_t> seeds{1, 2, 3, 4, 5};
  double iterationsPerCustomer = 10;
  double alpha = 0.05;
  int firstTest = 0;
  int jobs = 0;
  std::string instancesDir;
  bool quiet = false;
};

// Runs the race on `archive` and stores its summary there. Throws InputError
// for unknown or missing instances, or validation instances that trained.
evolve::ValidationSummary runValidation(evolve::Archive& archive, const ValidateArgs& args);
// Markdown: the race's table and the best contender against each seed.
std::string validationSection(const evolve::ValidationSummary& summary);

}  // namespace ails::app

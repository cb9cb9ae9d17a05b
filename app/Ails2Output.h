#pragma once
// What AILS-II (SearchMethod.AILSII, run through run.sh) prints: a header of its
// settings, then a line for every new best solution,
//   solution quality: 27591.0 gap: 0.0000% K: 26 iteration: 8187 eta: 0.0100 omega: 13.0000 time: 4.71
// (time in seconds since its search began). It prints neither its routes nor its
// total iteration count, and has no seed option.

#include <optional>
#include <string>
#include <vector>

namespace ails::app {

struct Ails2Improvement {
  double cost = 0;
  int routes = 0;
  long long iteration = 0;
  double seconds = 0;
};

// The improvement lines in order; other lines are skipped.
std::vector<Ails2Improvement> parseAils2Output(const std::string& output);
// The last improvement at or before `budgetSeconds` of AILS-II's own clock.
// AILS-II stops only once the whole seconds elapsed exceed its limit, up to a
// second late; this takes the best it had when the budget ran out.
std::optional<Ails2Improvement> bestWithinBudget(const std::vector<Ails2Improvement>& improvements,
                                                 double budgetSeconds);

}  // namespace ails::app

#pragma once
// What an early-stop rule would have done in a run that evaluated every
// candidate in full (--no-early-stop, or a replay with it): each candidate of
// generations 1 on is judged again on its recorded runs, against the worst
// member of the population it was judged against, with the draws the run
// would have used. A stop is false when the candidate's fitness beat that
// worst member's: it would have entered the population on merit, and the rule
// would have lost it. This measures a rule's false-stop
// rate and saving exactly, without running anything, and calibrates the
// defaults.

#include "evolve/Archive.h"
#include "evolve/EvolveConfig.h"

namespace ails::evolve {

struct StopRuleOutcome {
  int judged = 0;          // candidates evaluated in full in generations 1 on
  int stopped = 0;         // of them, those the rule stops
  int falseStops = 0;      // of those, the ones whose fitness beat the worst member's
  long long runs = 0;      // the judged candidates' runs
  long long runsUsed = 0;  // of them, the runs the rule would have made

  double falseStopRate() const { return stopped > 0 ? static_cast<double>(falseStops) / stopped : 0.0; }
  double saving() const { return runs > 0 ? 1.0 - static_cast<double>(runsUsed) / static_cast<double>(runs) : 0.0; }
};

// `rule` gives the early-stop options; the archive gives everything else.
// Candidates whose runs are not all there (stopped, faulty) are not judged.
StopRuleOutcome simulateStopRule(const Archive& archive, const EvolveConfig& rule);

}  // namespace ails::evolve

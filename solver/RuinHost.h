#pragma once
// Runs a ruin heuristic and validates what it returns: ids in range, no depot,
// no duplicates, at most omega. A short selection is completed with random
// customers and counted, never hidden.

#include "solver/RuinHeuristic.h"
#include "solver/WorkingSolution.h"

#include <vector>

namespace ails::solver {

struct RuinStats {
  long long calls = 0;
  long long invalidIds = 0;   // out of range, depot or duplicate entries dropped
  long long underfilled = 0;  // calls completed by the fallback
  long long fallbackCustomers = 0;
  long long faultedCalls = 0;  // calls that ended with a runtime fault
};

// The read-only view a ruin heuristic sees of `solution`.
SolutionView makeSolutionView(const WorkingSolution& solution, const NeighbourLists& neighbours);

class RuinHost {
 public:
  explicit RuinHost(const NeighbourLists& neighbours);
  // The validated selection of exactly min(omega, n) customers.
  const std::vector<int>& select(RuinHeuristic& heuristic, const WorkingSolution& solution, int omega, Random& random,
                                 RuinStats& stats);

 private:
  const NeighbourLists* neighbours_;
  SelectionBuffer raw_;
  std::vector<int> selection_;
  std::vector<long long> chosen_;  // the call that chose each customer
  long long call_ = 0;
};

}  // namespace ails::solver

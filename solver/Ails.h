#pragma once
// The AILS loop (paper, section "AILS"; AILS-II's AILSII.java): greedy start,
// then ruin, recreate, feasibility phase and local search from the reference
// solution, with omega, d_r and the acceptance threshold adapted as it runs.

#include "solver/AdaptiveControl.h"
#include "solver/AilsParams.h"
#include "solver/NeighbourLists.h"
#include "solver/Recreate.h"
#include "solver/RuinHeuristic.h"
#include "solver/RuinHost.h"
#include "solver/Solution.h"
#include "solver/WorkingSolution.h"
#include "solver/search/LocalSearch.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ails::solver {

// The first limit reached stops the run; with none set it stops at once, and
// with only a target it runs until the target is reached.
struct StopRule {
  std::optional<double> seconds;
  std::optional<long long> iterations;
  std::optional<double> targetCost;  // stop once the best cost is at or below
};

// An iteration budget scaled with the instance: round(perCustomer x customers), at least 1
// (the budgets of `ails evolve` and of `ails bench --iterations-per-customer`).
long long scaledIterations(double perCustomer, int customers);

struct SearchProgress {
  double seconds = 0;
  long long iteration = 0;
  double bestCost = 0;
  double currentCost = 0;
  std::vector<double> omegas;  // one per ruin heuristic
  double eta = 0;
};

class SearchObserver {
 public:
  virtual ~SearchObserver() = default;
  virtual void onImprovement(const SearchProgress&) {}
  virtual void onTick(const SearchProgress&) {}  // about twice a second
};

struct RuinUsage {
  std::string name;
  long long uses = 0;
  long long improvements = 0;  // new bests found after this heuristic's ruin
  double finalOmega = 0;
  RuinStats faults;
  std::string lastFault;  // the heuristic's own account of its last runtime fault
};

struct SearchResult {
  Solution best;
  double cost = 0;
  long long iterations = 0;
  double seconds = 0;
  double secondsToBest = 0;
  long long iterationOfBest = 0;
  double initialCost = 0;
  double secondsToFirstSolution = 0;
  std::vector<RuinUsage> ruins;
  LocalSearchStats moves;
};

class Ails {
 public:
  // `ruins` are borrowed and must outlive run(); at least one.
  Ails(const Instance& instance, const NeighbourLists& neighbours, const AilsParams& params,
       std::vector<RuinHeuristic*> ruins, std::uint64_t seed);

  SearchResult run(const StopRule& stop, SearchObserver* observer = nullptr);

 private:
  const Instance& instance_;
  const NeighbourLists& neighbours_;
  AilsParams params_;
  std::vector<RuinHeuristic*> ruins_;
  Random random_;
};

}  // namespace ails::solver

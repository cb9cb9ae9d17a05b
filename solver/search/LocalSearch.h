#pragma once
// Granular local search of AILS: intra-route relocate, swap and 2-opt,
// inter-route relocate, swap, 2-opt* and SWAP*, and Or-opt as a rule (one
// operator per file beside this one), each move evaluated in O(1), restricted to the varphi nearest
// neighbours, first improvement in a random order.
//
// A solution over capacity is first repaired by AILS-II's feasibility phase
// (RepairRule::Ails2Phase, the default; search/FeasibilityPhase.h). Under
// RepairRule::Descent the repair and the search are one descent on distance
// plus a weighted capacity excess instead. The weight starts moderate, so that excess
// is removed where that is cheap, and grows a hundredfold whenever the descent stops
// with excess left, up to a weight larger than any distance change one move
// can make (a lexicographic objective). Only then is a new route opened: an
// empty route is kept available so that a repair always exists. The result is
// feasible and a local optimum for every move that keeps it feasible.
//
// Timestamps (as in HGS-CVRP) skip the pairs whose routes have not changed
// since the pair was last examined. Each pass starts only from the customers
// whose neighbours changed in the previous pass (SearchScope::ChangedNodes, the
// default, as AILS-II's flags), or from the customers of changed routes and
// those that have one of them among their varphi nearest (ChangedRoutes): after ruin
// and recreate only the touched part of the solution is searched, and nothing
// in a run costs O(n) but the route scope's random order.

#include "solver/AilsParams.h"
#include "solver/NeighbourLists.h"
#include "solver/Random.h"
#include "solver/WorkingSolution.h"
#include "solver/search/FeasibilityPhase.h"
#include "solver/search/MoveContext.h"
#include "solver/search/SwapStar.h"
#include "solver/search/TwoOptStar.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace ails::solver {

struct LocalSearchStats {
  long long relocate = 0, swap = 0, twoOpt = 0, twoOptStar = 0, swapStar = 0, orOpt = 0;
  long long feasibilityPhase = 0;  // moves of the feasibility phase (RepairRule::Ails2Phase)
};

class LocalSearch {
 public:
  // Reads varphi and the rules (scope, move choice, repair weight, SWAP*) from `params`.
  LocalSearch(const Instance& instance, const NeighbourLists& neighbours, const AilsParams& params = {});

  // Improves `solution` to a local optimum; the result is feasible.
  void run(WorkingSolution& solution, Random& random);

  // Binds a solution without searching it (run() does this itself), with the
  // lexicographic weight: for the tests, which evaluate operators on context().
  void attach(WorkingSolution& solution);
  const MoveContext& context() const { return context_; }
  MoveContext& context() { return context_; }
  SwapStar& swapStar() { return swapStar_; }

  // Penalised objective of a solution: cost + weight * excess.
  double objective(const WorkingSolution& solution) const;
  const LocalSearchStats& stats() const { return stats_; }

 private:
  enum class MoveKind { Relocate, Swap, TwoOpt, TwoOptStar, OrOpt };
  struct NodeMove {
    double delta = kNoMove;
    MoveKind kind = MoveKind::Relocate;
    int after = 0;  // the neighbour v, or 0 for a route start (relocate, 2-opt*)
    int route = 0;  // v's route
    bool reversed = false;
    int last = 0;  // an Or-opt string's last customer
  };
  NodeMove pairMove(const Endpoint& u, int v, bool firstOnly) const;
  void apply(int u, const NodeMove& move);
  void descendWithinRoute(int r);

  WorkingSolution& s() { return context_.solution(); }
  const WorkingSolution& s() const { return context_.solution(); }
  void stamp(int r) { routeStamp_[r] = ++clock_; }
  void collectCandidates(std::int64_t since, Random& random);
  bool improveNode(int u);
  bool improveToRouteStarts(int u, std::int64_t lastTested);
  bool openRouteForExcess();
  bool swapStarPhase();
  bool swapStarFromSeeds() const {
    return swapStarRule_ == SwapStarRule::Nodes || swapStarRule_ == SwapStarRule::Seeds;
  }

  const Instance* instance_;
  const NeighbourLists* neighbours_;
  int varphi_;
  SearchScope scope_;
  MoveChoice choice_;
  SwapStarRule swapStarRule_;
  bool orOpt_;
  bool intraAfterInter_;         // IntraRouteRule::AfterInterRoute
  std::vector<char> depotNear_;  // under DepotMovesRule::On: depotAmongNearest; else empty
  MoveContext context_;
  SwapStar swapStar_;
  TwoOptStar twoOptStar_;
  bool feasibilityFirst_;
  FeasibilityPhase feasibility_;
  void adaptWeight(bool firstDescentFeasible);
  double initialWeight_, lexicographicWeight_;  // equal under RepairWeight::Lexicographic
  bool adaptiveWeight_;
  int descents_ = 0, feasibleDescents_ = 0;  // since the weight last adapted
  // One clock for the object's life: stamps older than attach()'s `base_` mean "not this run".
  std::int64_t clock_ = 0, base_ = 0;
  std::vector<std::int64_t> routeStamp_, nodeTested_;
  std::int64_t lastSwapStarPhase_ = 0;
  std::vector<int> order_, rank_;  // random order of the customers and each one's place in it
  std::vector<int> candidates_;
  std::vector<std::int64_t> candidateMark_;
  std::int64_t candidateEpoch_ = 0;
  std::vector<int> reverseStart_, reverse_;      // who has v among its varphi nearest
  std::vector<std::pair<int, int>> routePairs_;  // SWAP*'s route pairs, first < second
  std::vector<int> pairMark_;                    // per route: 1 + the changed route that last listed it
  // Under SwapStarRule::Nodes and Seeds: the customers changed since the last SWAP* phase
  // (the node passes' candidates), and per route how many it holds.
  std::vector<int> swapStarSeeds_;
  std::vector<char> isSwapStarSeed_;
  std::vector<int> routeSeeds_;
  void addSwapStarSeeds(const std::vector<int>& customers);
  void clearSwapStarSeeds();
  LocalSearchStats stats_;
};

}  // namespace ails::solver

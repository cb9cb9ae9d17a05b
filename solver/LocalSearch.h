#pragma once
// Granular local search of AILS (intra-route shift, swap, 2-opt; inter-route
// shift, swap, 2-opt*, SWAP*), each move evaluated in O(1) from the per-node
// arrays, restricted to the varphi nearest neighbours, first improvement in a
// random order.
//
// The feasibility phase and the local search run as one descent on distance
// plus a weighted capacity excess. The weight starts moderate, so that excess
// is removed where that is cheap, and grows a hundredfold whenever the descent stops
// with excess left, up to a weight larger than any distance change one move
// can make (a lexicographic objective). Only then is a new route opened: an
// empty route is kept available so that a repair always exists. The result is
// feasible and a local optimum for every move that keeps it feasible.
//
// Timestamps (as in HGS-CVRP) skip the pairs whose routes have not changed
// since the pair was last examined, and each pass visits only the customers of
// changed routes and those that have one of them among their varphi nearest:
// after ruin and recreate only the touched part of the solution is searched.

#include "solver/NeighbourLists.h"
#include "solver/Random.h"
#include "solver/WorkingSolution.h"

#include <array>
#include <cstdint>
#include <vector>

namespace ails::solver {

struct LocalSearchStats {
  long long relocate = 0, swap = 0, twoOpt = 0, twoOptStar = 0, swapStar = 0;
};

class LocalSearch {
 public:
  LocalSearch(const Instance& instance, const NeighbourLists& neighbours, int varphi);

  // Improves `solution` to a local optimum; the result is feasible.
  void run(WorkingSolution& solution, Random& random);

  // Move evaluations, exposed for the delta tests: each returns the change of
  // the penalised objective that applying the move would make.
  double relocateDelta(int u, int v, int routeOfV) const;  // u after v (v = 0: at the start of routeOfV)
  double swapDelta(int u, int v) const;
  double twoOptDelta(int u, int v) const;  // same route
  double twoOptStarDelta(int u, int v, int routeOfV, bool reversed) const;
  void applyRelocate(int u, int v, int routeOfV);
  void applySwap(int u, int v);
  void applyTwoOpt(int u, int v);
  void applyTwoOptStar(int u, int v, int routeOfV, bool reversed);
  // Applies the best SWAP* (or relocation) between two routes if it improves
  // and returns the change it predicted (0 when no move improves).
  double swapStarMove(int r1, int r2);
  // SWAP* is tried only between routes whose polar sectors overlap.
  void computeSectors();
  bool sectorsOverlap(int r1, int r2) const;
  // Binds a solution without searching it (run() does this itself).
  void attach(WorkingSolution& solution);

  // Penalised objective of a solution: cost + weight * excess.
  double objective(const WorkingSolution& solution) const;
  const LocalSearchStats& stats() const { return stats_; }

 private:
  struct Insertion {
    double cost;
    int after;  // node after which to insert (0: route start)
  };
  using BestThree = std::array<Insertion, 3>;

  // A customer's place in its route, read once and shared by the evaluations.
  struct Endpoint {
    int node, route, pred, succ, loadThrough;
    double toPred, toSucc, bypass;  // d(pred, node), d(node, succ), d(pred, succ)
  };
  // An edge of a route into which a customer can go: after `after` (0: the depot).
  struct Gap {
    int after, before, route, loadThrough;
    double length;
  };
  Endpoint endpoint(int u) const;
  Gap gapAfter(int v) const;
  Gap routeStart(int r) const;
  double relocateCost(const Endpoint& u, const Gap& g) const;
  double swapCost(const Endpoint& u, const Endpoint& v) const;
  double twoOptCost(const Endpoint& u, const Endpoint& v) const;
  double twoOptStarCost(const Endpoint& u, const Gap& g, bool reversed) const;

  double penalty(int load) const { return load > capacity_ ? excessWeight_ * (load - capacity_) : 0.0; }
  double d(int i, int j) const { return instance_->dist(i, j); }
  int firstOf(int r) const { return s_->routeSize(r) ? s_->route(r).front() : 0; }
  void stamp(int r);
  void collectCandidates(std::int64_t since);
  bool improveNode(int u);
  bool openRouteForExcess();
  bool swapStarPhase();
  void preprocessInsertions(const std::vector<int>& movers, int to, bool everywhere);
  void computeSector(int r);
  Insertion bestInsertionWithout(int u, int removed) const;

  const Instance* instance_;
  const NeighbourLists* neighbours_;
  int varphi_;
  int capacity_;
  double excessWeight_, initialWeight_, lexicographicWeight_;
  WorkingSolution* s_ = nullptr;
  std::int64_t clock_ = 0;
  std::vector<std::int64_t> routeStamp_, nodeTested_;
  std::int64_t lastSwapStarPhase_ = 0;
  std::vector<int> polarAngle_;              // per customer, in [0, 65536)
  std::vector<std::pair<int, int>> sector_;  // per route: start and end angle
  std::vector<int> order_, rank_;            // random order of the customers and each one's place in it
  std::vector<int> candidates_;
  std::vector<std::int64_t> candidateMark_;
  std::int64_t candidateEpoch_ = 0;
  std::vector<int> reverseStart_, reverse_;  // who has v among its varphi nearest
  std::vector<int> movers1_, movers2_, linkedRoutes_;
  std::vector<std::int64_t> routeMark_, moverMark_;
  std::int64_t routeEpoch_ = 0, moverEpoch_ = 0;
  std::vector<BestThree> bestInsertion_;  // per customer, into the other route of the pair
  LocalSearchStats stats_;
};

}  // namespace ails::solver

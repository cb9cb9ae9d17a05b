#pragma once
// SWAP* (Vidal 2022): exchange u of one route with v of another, each going to
// its best position in the other route rather than the other's old place.
// The three best insertions of each customer into the other route are cached,
// so each (u, v) pair costs O(1). Short routes get the exact SWAP*; long ones
// (where L1 L2 exceeds varphi (L1 + L2)) a granular one, so that AGS-size
// routes stay cheap: only customers with one of their varphi nearest in the
// other route take part, inserted only next to those neighbours, and u and v
// must be such neighbours themselves (as AILS-II's SWAP* restricts to the k
// nearest). The pairs of routes worth trying are those whose polar sectors
// around the depot overlap. Given seeds (SwapStarRule::Nodes, Seeds), only the pairs
// of a seed and one of its varphi nearest in the other route are tried, as
// AILS-II tries SWAP* from its modified nodes.

#include "solver/NeighbourLists.h"
#include "solver/search/MoveContext.h"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace ails::solver {

class SwapStar {
 public:
  // `alwaysGranular`: the granular SWAP* also on short routes.
  SwapStar(const Instance& instance, const NeighbourLists& neighbours, int varphi, bool alwaysGranular = false);

  // Sectors are cached within a phase (a pass over the changed routes) and
  // recomputed for the routes a move changes; a new phase forgets them all.
  void beginPhase();
  bool sectorsOverlap(const MoveContext& context, int r1, int r2);

  // Applies the best SWAP* (or relocation) between two routes if it improves
  // and returns the change it predicted (0 when no move improves). `seeds`
  // (per node, nonzero for a seed) restricts the pairs to those of a seed.
  double improve(MoveContext& context, int r1, int r2, const std::vector<char>* seeds = nullptr);

 private:
  struct Insertion {
    double cost;
    int after;  // node after which to insert (0: route start)
  };
  using BestThree = std::array<Insertion, 3>;

  const std::pair<int, int>& sector(const MoveContext& context, int r);
  void collectMovers(const MoveContext& context, int r1, int r2, bool exact, const std::vector<char>* seeds);
  void preprocessInsertions(const MoveContext& context, const std::vector<int>& movers, int to, bool everywhere);
  void preprocessEverywhere(const MoveContext& context, const std::vector<int>& movers, int to);
  static void keepInsertion(BestThree& best, double cost, int after);
  Insertion bestInsertionWithout(const MoveContext& context, int u, int removed) const;

  const Instance* instance_;
  const NeighbourLists* neighbours_;
  int varphi_;
  bool alwaysGranular_;
  std::vector<int> polarAngle_;              // per customer, in [0, 65536)
  std::vector<std::pair<int, int>> sector_;  // per route: start and end angle
  std::vector<std::int64_t> sectorPhase_;    // per route: the phase its sector was computed in
  std::int64_t phase_ = 0;
  std::vector<int> movers1_, movers2_;
  std::vector<std::pair<int, int>> seedPairs_;  // (customer of r1, customer of r2), under seeds
  std::vector<std::int64_t> moverMark_;
  std::int64_t moverEpoch_ = 0;
  std::vector<BestThree> bestInsertion_;  // per customer, into the other route of the pair
  std::vector<double> removalGain_;       // per mover of the pair: the distance change of taking it out
  std::vector<double> gapLength_;         // per gap of the route being inserted into
};

}  // namespace ails::solver

#pragma once
// AILS-II's feasibility phase (Improvement/FeasibilityPhase.java), the
// `repair=ails2` rule: while some route is over capacity, apply the move
// between an overloaded route and a route with room that removes the most
// excess per unit of distance, chosen over all such moves (not the first
// found). A move must reduce the two routes' total excess (its gain); it is
// scored cost / gain when it shortens the solution and (cost + 1) / gain
// otherwise, ties going to the larger gain. The moves start from each
// customer u of an overloaded route: u after or before a neighbour v with
// room, u and v swapped, and 2-opt* of u against v (both ways); when the
// depot is among u's varphi nearest (AILS-II's lists hold it), u to the start
// of every route with room and 2-opt* there too. When none qualifies a route
// is opened: u, or the tail after u, goes to an empty route. Each applied move
// lowers the total excess, so the phase ends feasible.
//
// Simplifications, measured as a whole by the rule's ablation: AILS-II's SWAP*
// is a plain swap here, and moves are not followed by its intra-route search
// (the local search that follows covers both).

#include "solver/NeighbourLists.h"
#include "solver/search/MoveContext.h"
#include "solver/search/TwoOptStar.h"

#include <limits>
#include <vector>

namespace ails::solver {

class FeasibilityPhase {
 public:
  FeasibilityPhase(const Instance& instance, const NeighbourLists& neighbours, int varphi);

  // Makes the context's solution feasible, opening routes if it must;
  // returns the number of moves applied.
  int run(MoveContext& context, TwoOptStar& twoOptStar);
  // One move of the phase; false when none exists (no customer fits a route).
  // `fresh`: forget the kept moves (a new solution state).
  bool step(MoveContext& context, TwoOptStar& twoOptStar, bool fresh);

 private:
  enum class Kind { Relocate, Swap, TwoOptStar };
  static constexpr double kNone = std::numeric_limits<double>::infinity();  // the score of no move
  struct Move {
    double score = kNone;
    int gain = 0;
    Kind kind = Kind::Relocate;
    int u = 0, v = 0, route = 0;  // v: the neighbour, or 0 for the start of `route`
    bool reversed = false;
  };
  int gain(const LoadChange& loads) const;  // the excess a move removes
  void consider(double distance, int gain, Kind kind, int u, int v, int route, bool reversed);
  void scanFrom(const MoveContext& context, int u);
  void considerRouteStart(const MoveContext& context, const Endpoint& u, int route, bool bothWays);
  void scanIntoEmptyRoute(const MoveContext& context, int u, int empty);
  Move bestKept(const MoveContext& context, bool& reused);
  void apply(MoveContext& context, TwoOptStar& twoOptStar);
  int excess(int load) const { return load > capacity_ ? load - capacity_ : 0; }

  const NeighbourLists* neighbours_;
  int varphi_;
  int capacity_;
  std::vector<char> depotNear_;  // per customer: the depot is closer than its varphi-th neighbour
  Move best_;                    // the best move of the scan under way
  std::vector<Move> kept_;       // per route: its best move when it was last scanned
  std::vector<char> keptValid_;  // per route: kept_ is up to date
};

}  // namespace ails::solver

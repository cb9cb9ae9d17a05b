#include "solver/search/FeasibilityPhase.h"

#include "solver/search/Relocate.h"
#include "solver/search/Swap.h"

#include <algorithm>

namespace ails::solver {
FeasibilityPhase::FeasibilityPhase(const Instance& instance, const NeighbourLists& neighbours, int varphi)
    : neighbours_(&neighbours),
      varphi_(std::min(varphi, neighbours.k())),
      capacity_(instance.capacity()),
      depotNear_(depotAmongNearest(instance, neighbours, varphi_)) {}

int FeasibilityPhase::gain(const LoadChange& l) const {
  return excess(l.load1) + excess(l.load2) - excess(l.newLoad1) - excess(l.newLoad2);
}

void FeasibilityPhase::consider(double distance, int gain, Kind kind, int u, int v, int route, bool reversed) {
  const double score = (distance < 0 ? distance : distance + 1) / gain;
  if (score > best_.score || (score == best_.score && gain <= best_.gain)) return;
  best_ = {score, gain, kind, u, v, route, reversed};
}

// Loads first: a move that removes no excess is not considered, so its
// distances (the cache misses of a scan) are never read.
void FeasibilityPhase::scanFrom(const MoveContext& c, int u) {
  const WorkingSolution& s = c.solution();
  const Endpoint U = c.endpoint(u);
  const int* ring = neighbours_->of(u);
  for (int k = 0; k < varphi_; ++k) {
    const int v = ring[k];
    const int rv = s.routeOf(v);
    if (rv == U.route || s.routeLoad(rv) > capacity_) continue;
    const int relocateGain = gain(relocateLoads(c, u, U.route, rv));
    const int swapGain = gain(swapLoads(c, u, U.route, v, rv));
    const int throughV = s.loadThrough(v), throughPred = throughV - c.demand(v);
    int cutGain[2][2];  // [cut after v, cut before v][reversed]
    bool any = relocateGain > 0 || swapGain > 0;
    for (int reversed = 0; reversed < 2; ++reversed) {
      cutGain[0][reversed] = gain(twoOptStarLoads(c, U, rv, throughV, reversed));
      cutGain[1][reversed] = gain(twoOptStarLoads(c, U, rv, throughPred, reversed));
      any |= cutGain[0][reversed] > 0 || cutGain[1][reversed] > 0;
    }
    if (!any) continue;
    const Gap after = c.gapAfter(v), before = c.gapAfter(s.pred(v), rv);
    if (relocateGain > 0) {
      consider(relocateDistance(c, U, after), relocateGain, Kind::Relocate, u, v, rv, false);
      consider(relocateDistance(c, U, before), relocateGain, Kind::Relocate, u, before.after, rv, false);
    }
    if (swapGain > 0) consider(swapDistance(c, U, c.endpoint(v)), swapGain, Kind::Swap, u, v, rv, false);
    for (int reversed = 0; reversed < 2; ++reversed) {
      if (cutGain[0][reversed] > 0)
        consider(twoOptStarDistance(c, U, after, reversed), cutGain[0][reversed], Kind::TwoOptStar, u, v, rv, reversed);
      if (cutGain[1][reversed] > 0)
        consider(twoOptStarDistance(c, U, before, reversed), cutGain[1][reversed], Kind::TwoOptStar, u, before.after,
                 rv, reversed);
    }
  }
  if (!depotNear_[u]) return;
  for (int r = 0; r < s.numRoutes(); ++r) {
    if (r == U.route || s.routeLoad(r) > capacity_) continue;
    considerRouteStart(c, U, r, true);
  }
}

// u, or the tail after u (2-opt*; reversed too when `bothWays`), to the start of route r.
void FeasibilityPhase::considerRouteStart(const MoveContext& c, const Endpoint& U, int r, bool bothWays) {
  const int relocateGain = gain(relocateLoads(c, U.node, U.route, r));
  const int cutGain[2] = {gain(twoOptStarLoads(c, U, r, 0, false)), gain(twoOptStarLoads(c, U, r, 0, true))};
  if (relocateGain <= 0 && cutGain[0] <= 0 && (!bothWays || cutGain[1] <= 0)) return;
  const Gap start = c.routeStart(r);
  if (relocateGain > 0) consider(relocateDistance(c, U, start), relocateGain, Kind::Relocate, U.node, 0, r, false);
  for (int reversed = 0; reversed < (bothWays ? 2 : 1); ++reversed)
    if (cutGain[reversed] > 0)
      consider(twoOptStarDistance(c, U, start, reversed), cutGain[reversed], Kind::TwoOptStar, U.node, 0, r, reversed);
}

void FeasibilityPhase::scanIntoEmptyRoute(const MoveContext& c, int u, int empty) {
  considerRouteStart(c, c.endpoint(u), empty, false);
}

// Applies best_ and forgets the kept moves of the two routes it changes and of
// routes whose kept move goes into one of them.
void FeasibilityPhase::apply(MoveContext& c, TwoOptStar& twoOptStar) {
  const int from = c.solution().routeOf(best_.u), to = best_.route;
  switch (best_.kind) {
    case Kind::Relocate: applyRelocate(c, best_.u, best_.v, best_.route); break;
    case Kind::Swap: applySwap(c, best_.u, best_.v); break;
    case Kind::TwoOptStar: twoOptStar.apply(c, best_.u, best_.v, best_.route, best_.reversed); break;
  }
  for (std::size_t r = 0; r < kept_.size(); ++r)
    if (static_cast<int>(r) == from || static_cast<int>(r) == to || kept_[r].route == from || kept_[r].route == to)
      keptValid_[r] = 0;
}

// The best kept move over the overloaded routes, scanning those without one;
// `reused` tells whether some kept move was older than this call.
FeasibilityPhase::Move FeasibilityPhase::bestKept(const MoveContext& c, bool& reused) {
  const WorkingSolution& s = c.solution();
  kept_.resize(s.numRoutes());
  keptValid_.resize(s.numRoutes(), 0);
  Move chosen;
  reused = false;
  for (int r = 0; r < s.numRoutes(); ++r) {
    if (s.routeLoad(r) <= capacity_) continue;
    reused |= keptValid_[r];
    if (!keptValid_[r]) {
      best_ = {};
      for (int u : s.route(r)) scanFrom(c, u);
      kept_[r] = best_;
      keptValid_[r] = 1;
    }
    const Move& m = kept_[r];
    if (m.score < chosen.score || (m.score == chosen.score && m.gain > chosen.gain)) chosen = m;
  }
  return chosen;
}

bool FeasibilityPhase::step(MoveContext& c, TwoOptStar& twoOptStar, bool fresh) {
  WorkingSolution& s = c.solution();
  if (fresh) keptValid_.assign(s.numRoutes(), 0);
  bool reused = false;
  best_ = bestKept(c, reused);
  if (best_.score == kNone && reused) {  // a kept "no move" may be out of date: look at everything again
    keptValid_.assign(s.numRoutes(), 0);
    best_ = bestKept(c, reused);
  }
  if (best_.score == kNone) {
    int empty = -1;
    for (int r = 0; r < s.numRoutes() && empty < 0; ++r)
      if (s.routeSize(r) == 0) empty = r;
    if (empty < 0) empty = s.addEmptyRoute();
    for (int r = 0; r < s.numRoutes(); ++r)
      if (s.routeLoad(r) > capacity_)
        for (int u : s.route(r)) scanIntoEmptyRoute(c, u, empty);
    keptValid_.assign(s.numRoutes(), 0);  // every route may now move into the new one
    kept_.resize(s.numRoutes());
  }
  if (best_.score == kNone) return false;
  apply(c, twoOptStar);
  return true;
}

int FeasibilityPhase::run(MoveContext& c, TwoOptStar& twoOptStar) {
  int applied = 0;
  while (c.solution().excess() > 0 && step(c, twoOptStar, applied == 0)) ++applied;
  return applied;
}

}  // namespace ails::solver

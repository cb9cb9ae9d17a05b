#include "solver/search/FeasibilityPhase.h"

#include "solver/search/Relocate.h"
#include "solver/search/Swap.h"

#include <algorithm>

namespace ails::solver {
namespace {
constexpr double kNone = std::numeric_limits<double>::infinity();  // the score of no move
}  // namespace
FeasibilityPhase::FeasibilityPhase(const Instance& instance, const NeighbourLists& neighbours, int varphi)
    : neighbours_(&neighbours),
      varphi_(std::min(varphi, neighbours.k())),
      capacity_(instance.capacity()),
      depotNear_(instance.numNodes(), 0) {
  for (int u = 1; u < instance.numNodes(); ++u)
    depotNear_[u] = varphi_ == 0 || instance.dist(0, u) <= instance.dist(u, neighbours.of(u)[varphi_ - 1]);
}

void FeasibilityPhase::consider(const InterRouteChange& m, Kind kind, int u, int v, int route, bool reversed) {
  const int gain = excess(m.load1) + excess(m.load2) - excess(m.newLoad1) - excess(m.newLoad2);
  if (gain <= 0) return;
  const double score = (m.distance < 0 ? m.distance : m.distance + 1) / gain;
  if (score > best_.score || (score == best_.score && gain <= best_.gain)) return;
  best_ = {score, gain, kind, u, v, route, reversed};
}

void FeasibilityPhase::scanFrom(const MoveContext& c, int u) {
  const WorkingSolution& s = c.solution();
  const Endpoint U = c.endpoint(u);
  const int* ring = neighbours_->of(u);
  for (int k = 0; k < varphi_; ++k) {
    const int v = ring[k];
    const int rv = s.routeOf(v);
    if (rv == U.route || s.routeLoad(rv) > capacity_) continue;
    const Gap after = c.gapAfter(v), before = c.gapAfter(s.pred(v), rv);
    consider(relocateChange(c, U, after), Kind::Relocate, u, v, rv, false);
    consider(relocateChange(c, U, before), Kind::Relocate, u, before.after, rv, false);
    consider(swapChange(c, U, c.endpoint(v)), Kind::Swap, u, v, rv, false);
    for (bool reversed : {false, true}) {
      consider(twoOptStarChange(c, U, after, reversed), Kind::TwoOptStar, u, v, rv, reversed);
      consider(twoOptStarChange(c, U, before, reversed), Kind::TwoOptStar, u, before.after, rv, reversed);
    }
  }
  if (!depotNear_[u]) return;
  for (int r = 0; r < s.numRoutes(); ++r) {
    if (r == U.route || s.routeLoad(r) > capacity_) continue;
    const Gap start = c.routeStart(r);
    consider(relocateChange(c, U, start), Kind::Relocate, u, 0, r, false);
    for (bool reversed : {false, true})
      consider(twoOptStarChange(c, U, start, reversed), Kind::TwoOptStar, u, 0, r, reversed);
  }
}

void FeasibilityPhase::scanIntoEmptyRoute(const MoveContext& c, int u, int empty) {
  const Endpoint U = c.endpoint(u);
  const Gap start = c.routeStart(empty);
  consider(relocateChange(c, U, start), Kind::Relocate, u, 0, empty, false);
  consider(twoOptStarChange(c, U, start, false), Kind::TwoOptStar, u, 0, empty, false);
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

// SWAP* (Vidal 2022): exchange u of one route with v of another, each going to
// its best position in the other route rather than the other's old place.
// The three best insertions of each customer into the other route are cached,
// so each (u, v) pair costs O(1). Route pairs are those linked by a neighbour
// whose polar sectors around the depot overlap. Short routes get the exact
// SWAP*; long ones (where L1 L2 exceeds varphi (L1 + L2)) a granular one, so
// that AGS-size routes stay cheap: only customers with one of their varphi
// nearest in the other route take part, inserted only next to those
// neighbours, and u and v must be such neighbours themselves (as AILS-II's
// SWAP* restricts to the k nearest).

#include "solver/LocalSearch.h"

#include <limits>

namespace ails::solver {
namespace {
constexpr double kEps = 1e-7;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

int positiveMod(int a) { return ((a % 65536) + 65536) % 65536; }
}  // namespace

void LocalSearch::computeSectors() {
  sector_.assign(s_->numRoutes(), {0, 0});
  for (int r = 0; r < s_->numRoutes(); ++r) computeSector(r);
}

// The smallest arc (start, end) around the depot that holds all of the route's customers.
void LocalSearch::computeSector(int r) {
  const auto& nodes = s_->route(r);
  if (nodes.empty()) return;
  int start = polarAngle_[nodes[0]], end = start;
  for (int u : nodes) {
    const int a = polarAngle_[u];
    if (positiveMod(a - start) <= positiveMod(end - start)) continue;  // already enclosed
    if (positiveMod(a - end) <= positiveMod(start - a))
      end = a;
    else
      start = a;
  }
  sector_[r] = {start, end};
}

bool LocalSearch::sectorsOverlap(int r1, int r2) const {
  if (!instance_->hasCoordinates()) return true;
  const auto [s1, e1] = sector_[r1];
  const auto [s2, e2] = sector_[r2];
  return positiveMod(s2 - s1) <= positiveMod(e1 - s1) || positiveMod(s1 - s2) <= positiveMod(e2 - s2);
}

void LocalSearch::preprocessInsertions(const std::vector<int>& movers, int to, bool everywhere) {
  for (int u : movers) {
    BestThree& best = bestInsertion_[u];
    best.fill({kInfinity, -1});
    auto offer = [&](int after) {
      for (const Insertion& b : best)
        if (b.after == after) return;
      const int before = after ? s_->succ(after) : firstOf(to);
      const double cost = d(after, u) + d(u, before) - d(after, before);
      if (cost >= best[2].cost) return;
      best[2] = {cost, after};
      if (best[2].cost < best[1].cost) std::swap(best[1], best[2]);
      if (best[1].cost < best[0].cost) std::swap(best[0], best[1]);
    };
    if (everywhere) {
      offer(0);
      for (int w : s_->route(to)) offer(w);
      continue;
    }
    const int* ring = neighbours_->of(u);
    for (int k = 0; k < varphi_; ++k) {
      const int w = ring[k];
      if (s_->routeOf(w) != to) continue;
      offer(w);
      offer(s_->pred(w));
    }
  }
}

// Cheapest insertion of u into the route of `removed` once `removed` has left it.
LocalSearch::Insertion LocalSearch::bestInsertionWithout(int u, int removed) const {
  const int pv = s_->pred(removed), y = s_->succ(removed);
  Insertion best{d(pv, u) + d(u, y) - d(pv, y), pv};  // into the gap `removed` leaves
  const int route = s_->routeOf(removed);
  for (const Insertion& option : bestInsertion_[u]) {
    if (option.after < 0 || option.cost >= best.cost) break;
    const int next = option.after ? s_->succ(option.after) : firstOf(route);
    if (option.after != removed && next != removed) return option;
  }
  return best;
}

// Tries the routes changed since the previous phase against the routes they
// are linked to by a neighbour; true if some move improved.
bool LocalSearch::swapStarPhase() {
  computeSectors();
  const std::int64_t since = lastSwapStarPhase_;
  lastSwapStarPhase_ = clock_;
  bool improved = false;
  if (routeMark_.size() < static_cast<std::size_t>(s_->numRoutes())) routeMark_.resize(s_->numRoutes(), 0);
  for (int r1 = 0; r1 < s_->numRoutes(); ++r1) {
    if (routeStamp_[r1] <= since) continue;
    linkedRoutes_.clear();
    ++routeEpoch_;
    for (int u : s_->route(r1)) {
      const int* ring = neighbours_->of(u);
      for (int k = 0; k < varphi_; ++k) {
        const int r2 = s_->routeOf(ring[k]);
        if (r2 == r1 || routeMark_[r2] == routeEpoch_) continue;
        routeMark_[r2] = routeEpoch_;
        linkedRoutes_.push_back(r2);
      }
    }
    for (int r2 : linkedRoutes_) {
      if (r2 < r1 && routeStamp_[r2] > since) continue;  // done from r2's side
      if (!sectorsOverlap(r1, r2)) continue;
      if (swapStarMove(r1, r2) < 0) {
        improved = true;
        computeSector(r1);
        computeSector(r2);
      }
    }
  }
  return improved;
}

double LocalSearch::swapStarMove(int r1, int r2) {
  if (r1 == r2) return 0.0;
  // Short routes: every customer, every position, every pair (exact SWAP*).
  // Long routes: movers are the customers with a neighbour in the other route
  // and those that are a neighbour of a customer of the other.
  const int n1 = s_->routeSize(r1), n2 = s_->routeSize(r2);
  const bool exact = n1 * n2 <= varphi_ * (n1 + n2);
  movers1_.clear();
  movers2_.clear();
  ++moverEpoch_;
  auto addMover = [&](std::vector<int>& movers, int w) {
    if (moverMark_[w] == moverEpoch_) return;
    moverMark_[w] = moverEpoch_;
    movers.push_back(w);
  };
  for (int side = 0; side < 2; ++side) {
    const int from = side ? r2 : r1, to = side ? r1 : r2;
    auto& own = side ? movers2_ : movers1_;
    auto& other = side ? movers1_ : movers2_;
    for (int w : s_->route(from)) {
      if (exact) {
        own.push_back(w);
        continue;
      }
      const int* ring = neighbours_->of(w);
      for (int k = 0; k < varphi_; ++k)
        if (s_->routeOf(ring[k]) == to) {
          addMover(own, w);
          addMover(other, ring[k]);
        }
    }
  }
  if (movers1_.empty() && movers2_.empty()) return 0.0;
  preprocessInsertions(movers1_, r2, exact);
  preprocessInsertions(movers2_, r1, exact);
  const int l1 = s_->routeLoad(r1), l2 = s_->routeLoad(r2);
  const double basePenalty = penalty(l1) + penalty(l2);
  auto removalGain = [&](int w) { return d(s_->pred(w), s_->succ(w)) - d(s_->pred(w), w) - d(w, s_->succ(w)); };

  double bestDelta = -kEps;
  int bestU = 0, bestV = 0;
  Insertion insU{0, -1}, insV{0, -1};
  // Pairs linked by the granular neighbourhood (either way round).
  auto tryPair = [&](int u, int v) {
    const int qu = instance_->demand(u), qv = instance_->demand(v);
    const double pen = penalty(l1 - qu + qv) + penalty(l2 - qv + qu) - basePenalty;
    const double partial = pen + removalGain(u) + removalGain(v);
    // Insertions cost at least zero where the triangle inequality holds; EXPLICIT and rounded
    // instances can break it, so this prunes a few improving pairs there (never a wrong delta).
    if (partial >= bestDelta) return;
    const Insertion iu = bestInsertionWithout(u, v), iv = bestInsertionWithout(v, u);
    const double delta = partial + iu.cost + iv.cost;
    if (delta < bestDelta) bestDelta = delta, bestU = u, bestV = v, insU = iu, insV = iv;
  };
  if (exact) {
    for (int u : movers1_)
      for (int v : movers2_) tryPair(u, v);
  }
  for (int side = 0; side < 2 && !exact; ++side)
    for (int w : side ? movers2_ : movers1_) {
      const int* ring = neighbours_->of(w);
      for (int k = 0; k < varphi_; ++k) {
        const int z = ring[k];
        if (s_->routeOf(z) != (side ? r1 : r2)) continue;
        if (side)
          tryPair(z, w);
        else
          tryPair(w, z);
      }
    }
  // Plain relocations between the two routes, at the cached best position.
  for (int side = 0; side < 2; ++side) {
    const int from = side ? r2 : r1, to = side ? r1 : r2;
    const int lf = s_->routeLoad(from), lt = s_->routeLoad(to);
    for (int w : side ? movers2_ : movers1_) {
      const int q = instance_->demand(w);
      const Insertion& ins = bestInsertion_[w][0];
      if (ins.after < 0) continue;
      const double delta = removalGain(w) + ins.cost + penalty(lf - q) + penalty(lt + q) - basePenalty;
      if (delta < bestDelta) {
        bestDelta = delta;
        bestU = side ? 0 : w, bestV = side ? w : 0;
        insU = side ? Insertion{0, -1} : ins;
        insV = side ? ins : Insertion{0, -1};
      }
    }
  }
  if (bestU == 0 && bestV == 0) return 0.0;

  if (bestU) s_->remove(bestU);
  if (bestV) s_->remove(bestV);
  if (bestU) s_->insertAfter(bestU, r2, insU.after);
  if (bestV) s_->insertAfter(bestV, r1, insV.after);
  stamp(r1);
  stamp(r2);
  ++stats_.swapStar;
  return bestDelta;
}

}  // namespace ails::solver

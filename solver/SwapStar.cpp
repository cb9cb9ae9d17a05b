// SWAP* (Vidal 2022): exchange u of one route with v of another, each going to
// its best position in the other route rather than the other's old place.
// The three best insertion positions of every customer into the other route
// are cached, so each (u, v) pair costs O(1); only route pairs whose polar
// sectors around the depot overlap are tried.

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

// The smallest arc (start, end) from the depot that holds all of the route's customers.
void LocalSearch::computeSector(int r) {
  const auto& nodes = s_->route(r);
  if (nodes.empty()) return;
  int start = polarAngle_[nodes[0]], end = start;
  for (int u : nodes) {
    const int a = polarAngle_[u];
    if (positiveMod(a - start) <= positiveMod(end - start)) continue;  // already enclosed
    if (positiveMod(a - end) <= positiveMod(start - a)) end = a;
    else start = a;
  }
  sector_[r] = {start, end};
}

bool LocalSearch::sectorsOverlap(int r1, int r2) const {
  if (!instance_->hasCoordinates()) return true;
  const auto [s1, e1] = sector_[r1];
  const auto [s2, e2] = sector_[r2];
  return positiveMod(s2 - s1) <= positiveMod(e1 - s1) || positiveMod(s1 - s2) <= positiveMod(e2 - s2);
}

void LocalSearch::preprocessInsertions(int from, int to) {
  const auto& target = s_->route(to);
  for (int u : s_->route(from)) {
    BestThree& best = bestInsertion_[u];
    best.fill({kInfinity, -1});
    auto offer = [&](double cost, int after) {
      if (cost >= best[2].cost) return;
      best[2] = {cost, after};
      if (best[2].cost < best[1].cost) std::swap(best[1], best[2]);
      if (best[1].cost < best[0].cost) std::swap(best[0], best[1]);
    };
    int previous = 0;
    for (int p : target) {
      offer(d(previous, u) + d(u, p) - d(previous, p), previous);
      previous = p;
    }
    offer(d(previous, u) + d(u, 0) - d(previous, 0), previous);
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

bool LocalSearch::swapStarPhase() {
  computeSectors();
  bool improved = false;
  for (int r1 = 0; r1 < s_->numRoutes(); ++r1) {
    const std::int64_t lastTested = routeSwapStarTested_[r1];
    routeSwapStarTested_[r1] = clock_;
    for (int r2 = r1 + 1; r2 < s_->numRoutes(); ++r2) {
      if (s_->routeSize(r1) == 0 || s_->routeSize(r2) == 0) continue;
      if (routeStamp_[r1] <= lastTested && routeStamp_[r2] <= lastTested) continue;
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
  preprocessInsertions(r1, r2);
  preprocessInsertions(r2, r1);
  const int l1 = s_->routeLoad(r1), l2 = s_->routeLoad(r2);
  const double basePenalty = penalty(l1) + penalty(l2);
  auto removalGain = [&](int w) { return d(s_->pred(w), s_->succ(w)) - d(s_->pred(w), w) - d(w, s_->succ(w)); };

  double bestDelta = -kEps;
  int bestU = 0, bestV = 0;
  Insertion insU{0, -1}, insV{0, -1};
  for (int u : s_->route(r1)) {
    const int qu = instance_->demand(u);
    const double gainU = removalGain(u);
    for (int v : s_->route(r2)) {
      const int qv = instance_->demand(v);
      const double pen = penalty(l1 - qu + qv) + penalty(l2 - qv + qu) - basePenalty;
      const double partial = pen + gainU + removalGain(v);
      if (partial >= bestDelta) continue;  // insertions cost at least zero (triangle inequality)
      const Insertion iu = bestInsertionWithout(u, v), iv = bestInsertionWithout(v, u);
      const double delta = partial + iu.cost + iv.cost;
      if (delta < bestDelta) bestDelta = delta, bestU = u, bestV = v, insU = iu, insV = iv;
    }
  }
  // Plain relocations between the two routes, at the cached best position.
  for (int side = 0; side < 2; ++side) {
    const int from = side ? r2 : r1, to = side ? r1 : r2;
    const int lf = s_->routeLoad(from), lt = s_->routeLoad(to);
    for (int w : s_->route(from)) {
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
  if (bestU) s_->insertAt(bestU, r2, insU.after ? s_->position(insU.after) + 1 : 0);
  if (bestV) s_->insertAt(bestV, r1, insV.after ? s_->position(insV.after) + 1 : 0);
  stamp(r1);
  stamp(r2);
  ++stats_.swapStar;
  return bestDelta;
}

}  // namespace ails::solver

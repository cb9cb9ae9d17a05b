#include "solver/search/SwapStar.h"

#include <cmath>

namespace ails::solver {
namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();

int positiveMod(int a) { return ((a % 65536) + 65536) % 65536; }
}  // namespace

SwapStar::SwapStar(const Instance& instance, const NeighbourLists& neighbours, int varphi, bool alwaysGranular)
    : instance_(&instance),
      neighbours_(&neighbours),
      varphi_(varphi),
      alwaysGranular_(alwaysGranular),
      polarAngle_(instance.numNodes(), 0),
      moverMark_(instance.numNodes(), 0),
      bestInsertion_(instance.numNodes()),
      removalGain_(instance.numNodes(), 0.0) {
  if (!instance.hasCoordinates()) return;
  for (int i = 1; i < instance.numNodes(); ++i) {
    const double a = std::atan2(instance.y(i) - instance.y(0), instance.x(i) - instance.x(0));
    polarAngle_[i] = static_cast<int>(std::lround(32768.0 * a / M_PI)) & 65535;
  }
}

void SwapStar::beginPhase() { ++phase_; }

// The smallest arc (start, end) around the depot that holds all of the route's customers.
const std::pair<int, int>& SwapStar::sector(const MoveContext& c, int r) {
  if (static_cast<int>(sector_.size()) <= r) {
    sector_.resize(r + 1);
    sectorPhase_.resize(r + 1, 0);
  }
  if (sectorPhase_[r] == phase_) return sector_[r];
  sectorPhase_[r] = phase_;
  const auto& nodes = c.solution().route(r);
  if (nodes.empty()) return sector_[r] = {0, 0};
  int start = polarAngle_[nodes[0]], end = start;
  for (int u : nodes) {
    const int a = polarAngle_[u];
    if (positiveMod(a - start) <= positiveMod(end - start)) continue;  // already enclosed
    if (positiveMod(a - end) <= positiveMod(start - a))
      end = a;
    else
      start = a;
  }
  return sector_[r] = {start, end};
}

bool SwapStar::sectorsOverlap(const MoveContext& c, int r1, int r2) {
  if (!instance_->hasCoordinates()) return true;
  const auto [s1, e1] = sector(c, r1);
  const auto [s2, e2] = sector(c, r2);
  return positiveMod(s2 - s1) <= positiveMod(e1 - s1) || positiveMod(s1 - s2) <= positiveMod(e2 - s2);
}

// Short routes: every customer moves (exact SWAP*). Long routes: the customers
// with a neighbour in the other route and those that are a neighbour of a
// customer of the other. With seeds: the seeds with a neighbour in the other
// route, and those neighbours.
void SwapStar::collectMovers(const MoveContext& c, int r1, int r2, bool exact, const std::vector<char>* seeds) {
  const WorkingSolution& s = c.solution();
  movers1_.clear();
  movers2_.clear();
  seedPairs_.clear();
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
    for (int w : s.route(from)) {
      if (seeds && !(*seeds)[w]) continue;
      if (exact && !seeds) {
        own.push_back(w);
        continue;
      }
      const int* ring = neighbours_->of(w);
      for (int k = 0; k < varphi_; ++k)
        if (s.routeOf(ring[k]) == to) {
          addMover(own, w);
          addMover(other, ring[k]);
          if (seeds) seedPairs_.push_back(side ? std::pair{ring[k], w} : std::pair{w, ring[k]});
        }
    }
  }
}

// Keeps the three cheapest insertions, cheapest first.
void SwapStar::keepInsertion(BestThree& best, double cost, int after) {
  if (cost >= best[2].cost) return;
  best[2] = {cost, after};
  if (best[2].cost < best[1].cost) std::swap(best[1], best[2]);
  if (best[1].cost < best[0].cost) std::swap(best[0], best[1]);
}

void SwapStar::preprocessInsertions(const MoveContext& c, const std::vector<int>& movers, int to, bool everywhere) {
  if (everywhere) {
    preprocessEverywhere(c, movers, to);
    return;
  }
  const WorkingSolution& s = c.solution();
  for (int u : movers) {
    BestThree& best = bestInsertion_[u];
    best.fill({kInfinity, -1});
    auto offer = [&](int after) {
      for (const Insertion& b : best)
        if (b.after == after) return;  // w and the successor of another neighbour can name one gap twice
      const int before = after ? s.succ(after) : c.firstOf(to);
      keepInsertion(best, c.d(after, u) + c.d(u, before) - c.d(after, before), after);
    };
    const int* ring = neighbours_->of(u);
    for (int k = 0; k < varphi_; ++k) {
      const int w = ring[k];
      if (s.routeOf(w) != to) continue;
      offer(w);
      offer(s.pred(w));
    }
  }
}

// Every gap (a, b) of `to`, each once. The gaps' own lengths are read once for
// all movers, and d(u, b) of one gap is d(a, u) of the next (distances are
// symmetric), so a mover costs one distance per gap: these reads are the
// cache misses that dominate SWAP* on long routes.
void SwapStar::preprocessEverywhere(const MoveContext& c, const std::vector<int>& movers, int to) {
  const std::vector<int>& nodes = c.solution().route(to);
  const int gaps = static_cast<int>(nodes.size()) + 1;
  gapLength_.resize(gaps);
  for (int i = 0, a = 0; i < gaps; ++i) {
    const int b = i + 1 < gaps ? nodes[i] : 0;
    gapLength_[i] = c.d(a, b);
    a = b;
  }
  for (int u : movers) {
    BestThree& best = bestInsertion_[u];
    best.fill({kInfinity, -1});
    double toA = c.d(0, u);
    for (int i = 0, a = 0; i < gaps; ++i) {
      const int b = i + 1 < gaps ? nodes[i] : 0;
      const double toB = c.d(u, b);
      keepInsertion(best, toA + toB - gapLength_[i], a);
      a = b;
      toA = toB;
    }
  }
}

// Cheapest insertion of u into the route of `removed` once `removed` has left it.
SwapStar::Insertion SwapStar::bestInsertionWithout(const MoveContext& c, int u, int removed) const {
  const WorkingSolution& s = c.solution();
  const int pv = s.pred(removed), y = s.succ(removed);
  Insertion best{c.d(pv, u) + c.d(u, y) - c.d(pv, y), pv};  // into the gap `removed` leaves
  const int route = s.routeOf(removed);
  for (const Insertion& option : bestInsertion_[u]) {
    if (option.after < 0 || option.cost >= best.cost) break;
    const int next = option.after ? s.succ(option.after) : c.firstOf(route);
    if (option.after != removed && next != removed) return option;
  }
  return best;
}

double SwapStar::improve(MoveContext& c, int r1, int r2, const std::vector<char>* seeds) {
  if (r1 == r2) return 0.0;
  WorkingSolution& s = c.solution();
  const int n1 = s.routeSize(r1), n2 = s.routeSize(r2);
  const bool exact = !alwaysGranular_ && n1 * n2 <= varphi_ * (n1 + n2);
  collectMovers(c, r1, r2, exact, seeds);
  if (movers1_.empty() && movers2_.empty()) return 0.0;
  preprocessInsertions(c, movers1_, r2, exact);
  preprocessInsertions(c, movers2_, r1, exact);
  const int l1 = s.routeLoad(r1), l2 = s.routeLoad(r2);
  const double basePenalty = c.penalty(l1) + c.penalty(l2);
  // Each mover's removal gain once: the exact SWAP* pairs every mover with every other.
  for (const auto* movers : {&movers1_, &movers2_})
    for (int w : *movers) removalGain_[w] = c.d(s.pred(w), s.succ(w)) - c.d(s.pred(w), w) - c.d(w, s.succ(w));

  double bestDelta = -kImprovement;
  int bestU = 0, bestV = 0;
  Insertion insU{0, -1}, insV{0, -1};
  auto tryPair = [&](int u, int v) {
    const int qu = c.demand(u), qv = c.demand(v);
    const double pen = c.penalty(l1 - qu + qv) + c.penalty(l2 - qv + qu) - basePenalty;
    const double partial = pen + removalGain_[u] + removalGain_[v];
    // Insertions cost at least zero where the triangle inequality holds; EXPLICIT and rounded
    // instances can break it, so this prunes a few improving pairs there (never a wrong delta).
    if (partial >= bestDelta) return;
    const Insertion iu = bestInsertionWithout(c, u, v), iv = bestInsertionWithout(c, v, u);
    const double delta = partial + iu.cost + iv.cost;
    if (delta < bestDelta) bestDelta = delta, bestU = u, bestV = v, insU = iu, insV = iv;
  };
  if (seeds) {
    for (const auto& [u, v] : seedPairs_) tryPair(u, v);
  } else if (exact) {
    for (int u : movers1_)
      for (int v : movers2_) tryPair(u, v);
  }
  // Granular: pairs linked by the neighbourhood (either way round).
  for (int side = 0; side < 2 && !exact && !seeds; ++side)
    for (int w : side ? movers2_ : movers1_) {
      const int* ring = neighbours_->of(w);
      for (int k = 0; k < varphi_; ++k) {
        const int z = ring[k];
        if (s.routeOf(z) != (side ? r1 : r2)) continue;
        if (side)
          tryPair(z, w);
        else
          tryPair(w, z);
      }
    }
  // Plain relocations between the two routes, at the cached best position.
  for (int side = 0; side < 2; ++side) {
    const int from = side ? r2 : r1, to = side ? r1 : r2;
    const int lf = s.routeLoad(from), lt = s.routeLoad(to);
    for (int w : side ? movers2_ : movers1_) {
      const int q = c.demand(w);
      const Insertion& ins = bestInsertion_[w][0];
      if (ins.after < 0) continue;
      const double delta = removalGain_[w] + ins.cost + c.penalty(lf - q) + c.penalty(lt + q) - basePenalty;
      if (delta < bestDelta) {
        bestDelta = delta;
        bestU = side ? 0 : w, bestV = side ? w : 0;
        insU = side ? Insertion{0, -1} : ins;
        insV = side ? ins : Insertion{0, -1};
      }
    }
  }
  if (bestU == 0 && bestV == 0) return 0.0;

  if (bestU) s.remove(bestU);
  if (bestV) s.remove(bestV);
  if (bestU) s.insertAfter(bestU, r2, insU.after);
  if (bestV) s.insertAfter(bestV, r1, insV.after);
  for (int r : {r1, r2})
    if (r < static_cast<int>(sectorPhase_.size())) sectorPhase_[r] = 0;  // recomputed when next asked
  return bestDelta;
}

}  // namespace ails::solver

#include "solver/LocalSearch.h"

#include "solver/Recreate.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ails::solver {
namespace {
constexpr double kEps = 1e-7;
constexpr double kNoMove = std::numeric_limits<double>::infinity();
}  // namespace

LocalSearch::LocalSearch(const Instance& instance, const NeighbourLists& neighbours, int varphi)
    : instance_(&instance),
      neighbours_(&neighbours),
      varphi_(std::min(varphi, neighbours.k())),
      capacity_(instance.capacity()),
      nodeTested_(instance.numNodes(), 0),
      polarAngle_(instance.numNodes(), 0),
      rank_(instance.numNodes(), 0),
      candidateMark_(instance.numNodes(), 0),
      moverMark_(instance.numNodes(), 0),
      bestInsertion_(instance.numNodes()) {
  // Reverse granular neighbourhoods, in compressed rows.
  reverseStart_.assign(instance.numNodes() + 1, 0);
  for (int u = 1; u < instance.numNodes(); ++u)
    for (int k = 0; k < varphi_; ++k) ++reverseStart_[neighbours.of(u)[k] + 1];
  for (int v = 0; v < instance.numNodes(); ++v) reverseStart_[v + 1] += reverseStart_[v];
  reverse_.resize(reverseStart_.back());
  std::vector<int> fill(reverseStart_.begin(), reverseStart_.end() - 1);
  for (int u = 1; u < instance.numNodes(); ++u)
    for (int k = 0; k < varphi_; ++k) reverse_[fill[neighbours.of(u)[k]]++] = u;

  if (instance.hasCoordinates()) {
    for (int i = 1; i < instance.numNodes(); ++i) {
      const double a = std::atan2(instance.y(i) - instance.y(0), instance.x(i) - instance.x(0));
      polarAngle_[i] = static_cast<int>(std::lround(32768.0 * a / M_PI)) & 65535;
    }
  }

  // One unit of excess must outweigh any distance a move can save (at most
  // six edges change, none longer than twice the farthest customer).
  double farthest = 0;
  for (int i = 1; i < instance.numNodes(); ++i) farthest = std::max(farthest, instance.dist(0, i));
  lexicographicWeight_ = 20.0 * farthest + 1.0;
  excessWeight_ = lexicographicWeight_;
  // The repair starts with HGS-CVRP's initial penalty, the longest distance per
  // unit of the largest demand, so that over-capacity is first removed where
  // it is cheap; the weight then grows a hundredfold while excess remains.
  int largestDemand = 1;
  double longest = 0;
  for (int i = 1; i < instance.numNodes(); ++i) {
    largestDemand = std::max(largestDemand, instance.demand(i));
    for (int k = 0; k < neighbours.k(); ++k) longest = std::max(longest, instance.dist(i, neighbours.of(i)[k]));
  }
  initialWeight_ = std::clamp(std::max(longest, farthest) / largestDemand, 0.1, lexicographicWeight_);
}

double LocalSearch::objective(const WorkingSolution& s) const {
  return s.cost() + excessWeight_ * static_cast<double>(s.excess());
}

void LocalSearch::attach(WorkingSolution& solution) {
  s_ = &solution;
  routeStamp_.assign(solution.numRoutes(), 0);
  lastSwapStarPhase_ = 0;
  for (int r = 0; r < solution.numRoutes(); ++r) routeStamp_[r] = solution.touched()[r] ? 1 : 0;
  std::fill(nodeTested_.begin(), nodeTested_.end(), 0);
  clock_ = 1;
  excessWeight_ = lexicographicWeight_;
}

void LocalSearch::stamp(int r) { routeStamp_[r] = ++clock_; }

void LocalSearch::run(WorkingSolution& solution, Random& random) {
  bool hasEmpty = false;
  for (int r = 0; r < solution.numRoutes(); ++r) hasEmpty |= solution.routeSize(r) == 0;
  if (!hasEmpty) solution.addEmptyRoute();
  attach(solution);
  if (solution.excess() > 0) excessWeight_ = initialWeight_;

  order_.clear();
  for (int u = 1; u < instance_->numNodes(); ++u)
    if (solution.contains(u)) order_.push_back(u);
  shuffle(order_, random);
  for (int i = 0; i < static_cast<int>(order_.size()); ++i) rank_[order_[i]] = i;

  // Node moves until none improves, then SWAP*; a new route only when the
  // solution is still over capacity after both (as AILS-II's feasibility
  // phase does), since opening one reshapes much of the solution.
  std::int64_t passStart = 0;
  for (;;) {
    collectCandidates(passStart);
    passStart = clock_;
    bool improved = false;
    for (int u : candidates_) improved |= improveNode(u);
    if (improved || swapStarPhase()) continue;
    if (s_->excess() == 0) break;
    if (excessWeight_ < lexicographicWeight_) {
      excessWeight_ = std::min(lexicographicWeight_, 100 * excessWeight_);
      for (int r = 0; r < s_->numRoutes(); ++r)
        if (s_->routeLoad(r) > capacity_) stamp(r);
      continue;
    }
    if (!openRouteForExcess()) break;
  }
  solution.removeEmptyRoutes();
  solution.clearTouched();
}

// The customers of routes changed since `since` and those that have one of
// them among their varphi nearest: nobody else can have an improving move.
void LocalSearch::collectCandidates(std::int64_t since) {
  candidates_.clear();
  ++candidateEpoch_;
  auto add = [&](int w) {
    if (candidateMark_[w] == candidateEpoch_) return;
    candidateMark_[w] = candidateEpoch_;
    candidates_.push_back(w);
  };
  for (int r = 0; r < s_->numRoutes(); ++r) {
    if (routeStamp_[r] <= since) continue;
    for (int w : s_->route(r)) {
      add(w);
      for (int i = reverseStart_[w]; i < reverseStart_[w + 1]; ++i) add(reverse_[i]);
    }
  }
  std::sort(candidates_.begin(), candidates_.end(), [&](int a, int b) { return rank_[a] < rank_[b]; });
}

bool LocalSearch::improveNode(int u) {
  const std::int64_t lastTested = nodeTested_[u];
  nodeTested_[u] = clock_;
  bool improved = false;
  const int* ring = neighbours_->of(u);
  Endpoint U = endpoint(u);
  for (int k = 0; k < varphi_; ++k) {
    const int v = ring[k];
    if (routeStamp_[U.route] <= lastTested && routeStamp_[s_->routeOf(v)] <= lastTested) continue;
    const Endpoint V = endpoint(v);
    const Gap afterV{v, V.succ, V.route, V.loadThrough, V.toSucc};
    const bool vFirst = V.pred == 0;
    const Gap start = vFirst ? Gap{0, v, V.route, 0, V.toPred} : Gap{};
    if (relocateCost(U, afterV) < -kEps) {
      applyRelocate(u, v, V.route);
    } else if (vFirst && relocateCost(U, start) < -kEps) {
      applyRelocate(u, 0, V.route);
    } else if (swapCost(U, V) < -kEps) {
      applySwap(u, v);
    } else if (U.route == V.route) {
      if (twoOptCost(U, V) >= -kEps) continue;
      applyTwoOpt(u, v);
    } else if (twoOptStarCost(U, afterV, false) < -kEps) {
      applyTwoOptStar(u, v, V.route, false);
    } else if (twoOptStarCost(U, afterV, true) < -kEps) {
      applyTwoOptStar(u, v, V.route, true);
    } else if (vFirst && twoOptStarCost(U, start, false) < -kEps) {
      applyTwoOptStar(u, 0, V.route, false);
    } else if (vFirst && twoOptStarCost(U, start, true) < -kEps) {
      applyTwoOptStar(u, 0, V.route, true);
    } else {
      continue;
    }
    improved = true;
    U = endpoint(u);
  }
  return improved;
}

LocalSearch::Endpoint LocalSearch::endpoint(int u) const {
  const int p = s_->pred(u), x = s_->succ(u);
  return {u, s_->routeOf(u), p, x, s_->loadThrough(u), d(p, u), d(u, x), d(p, x)};
}

LocalSearch::Gap LocalSearch::gapAfter(int v) const {
  const int y = s_->succ(v);
  return {v, y, s_->routeOf(v), s_->loadThrough(v), d(v, y)};
}

LocalSearch::Gap LocalSearch::routeStart(int r) const {
  const int y = firstOf(r);
  return {0, y, r, 0, d(0, y)};
}

// Moves the customer of an overloaded route whose move to an empty route is cheapest.
bool LocalSearch::openRouteForExcess() {
  int empty = -1;
  for (int r = s_->numRoutes() - 1; r >= 0 && empty < 0; --r)
    if (s_->routeSize(r) == 0) empty = r;
  if (empty < 0) return false;
  double bestDelta = -kEps;
  int best = 0;
  for (int r = 0; r < s_->numRoutes(); ++r) {
    if (s_->routeLoad(r) <= capacity_) continue;
    for (int u : s_->route(r)) {
      const double delta = relocateDelta(u, 0, empty);
      if (delta < bestDelta) bestDelta = delta, best = u;
    }
  }
  if (best == 0) return false;
  applyRelocate(best, 0, empty);
  s_->addEmptyRoute();
  routeStamp_.push_back(++clock_);
  return true;
}

double LocalSearch::relocateDelta(int u, int v, int rv) const {
  return relocateCost(endpoint(u), v ? gapAfter(v) : routeStart(rv));
}

double LocalSearch::relocateCost(const Endpoint& U, const Gap& g) const {
  const int u = U.node;
  if (g.after == u || g.before == u || (U.route == g.route && g.after == U.pred)) return kNoMove;
  double delta = U.bypass - U.toPred - U.toSucc + d(g.after, u) + d(u, g.before) - g.length;
  if (U.route != g.route) {
    const int q = instance_->demand(u), lu = s_->routeLoad(U.route), lv = s_->routeLoad(g.route);
    delta += penalty(lu - q) - penalty(lu) + penalty(lv + q) - penalty(lv);
  }
  return delta;
}

void LocalSearch::applyRelocate(int u, int v, int rv) {
  const int ru = s_->routeOf(u);
  s_->remove(u);
  s_->insertAfter(u, rv, v);
  stamp(ru);
  stamp(rv);
  ++stats_.relocate;
}

double LocalSearch::swapDelta(int u, int v) const { return swapCost(endpoint(u), endpoint(v)); }

double LocalSearch::swapCost(const Endpoint& U, const Endpoint& V) const {
  const int u = U.node, v = V.node;
  if (u == v) return kNoMove;
  if (U.succ == v && U.route == V.route) return d(U.pred, v) + d(v, u) + d(u, V.succ) - U.toPred - U.toSucc - V.toSucc;
  if (V.succ == u && U.route == V.route) return d(V.pred, u) + d(u, v) + d(v, U.succ) - V.toPred - V.toSucc - U.toSucc;
  double delta = d(U.pred, v) + d(v, U.succ) + d(V.pred, u) + d(u, V.succ) - U.toPred - U.toSucc - V.toPred - V.toSucc;
  if (U.route != V.route) {
    const int qu = instance_->demand(u), qv = instance_->demand(v);
    const int lu = s_->routeLoad(U.route), lv = s_->routeLoad(V.route);
    delta += penalty(lu - qu + qv) - penalty(lu) + penalty(lv - qv + qu) - penalty(lv);
  }
  return delta;
}

void LocalSearch::applySwap(int u, int v) {
  const int ru = s_->routeOf(u), rv = s_->routeOf(v);
  const int pu = s_->position(u), pv = s_->position(v);
  s_->mutableRoute(ru)[pu] = v;
  s_->mutableRoute(rv)[pv] = u;
  s_->refreshRoute(ru);
  if (rv != ru) s_->refreshRoute(rv);
  stamp(ru);
  stamp(rv);
  ++stats_.swap;
}

double LocalSearch::twoOptDelta(int u, int v) const { return twoOptCost(endpoint(u), endpoint(v)); }

double LocalSearch::twoOptCost(const Endpoint& U, const Endpoint& V) const {
  if (U.node == V.node || U.route != V.route) return kNoMove;
  const bool uFirst = s_->position(U.node) < s_->position(V.node);
  const Endpoint& a = uFirst ? U : V;
  const Endpoint& b = uFirst ? V : U;
  if (a.succ == b.node) return kNoMove;
  return d(a.node, b.node) + d(a.succ, b.succ) - a.toSucc - b.toSucc;
}

void LocalSearch::applyTwoOpt(int u, int v) {
  const int r = s_->routeOf(u);
  const int from = std::min(s_->position(u), s_->position(v)) + 1;
  const int to = std::max(s_->position(u), s_->position(v));
  auto& nodes = s_->mutableRoute(r);
  std::reverse(nodes.begin() + from, nodes.begin() + to + 1);
  s_->refreshRoute(r);
  stamp(r);
  ++stats_.twoOpt;
}

double LocalSearch::twoOptStarDelta(int u, int v, int rv, bool reversed) const {
  return twoOptStarCost(endpoint(u), v ? gapAfter(v) : routeStart(rv), reversed);
}

double LocalSearch::twoOptStarCost(const Endpoint& U, const Gap& g, bool reversed) const {
  if (U.route == g.route) return kNoMove;
  const int u = U.node, x = U.succ, v = g.after, y = g.before;
  const int cu = U.loadThrough, cv = g.loadThrough;
  const int l1 = s_->routeLoad(U.route), l2 = s_->routeLoad(g.route);
  double delta;
  int n1, n2;
  if (!reversed) {
    delta = d(u, y) + d(v, x) - U.toSucc - g.length;
    n1 = cu + l2 - cv;
    n2 = cv + l1 - cu;
  } else {
    delta = d(u, v) + d(x, y) - U.toSucc - g.length;
    n1 = cu + cv;
    n2 = l1 - cu + l2 - cv;
  }
  return delta + penalty(n1) + penalty(n2) - penalty(l1) - penalty(l2);
}

void LocalSearch::applyTwoOptStar(int u, int v, int rv, bool reversed) {
  const int ru = s_->routeOf(u);
  const auto& r1 = s_->route(ru);
  const auto& r2 = s_->route(rv);
  const int cut1 = s_->position(u) + 1, cut2 = v ? s_->position(v) + 1 : 0;
  std::vector<int> head1(r1.begin(), r1.begin() + cut1), tail1(r1.begin() + cut1, r1.end());
  std::vector<int> head2(r2.begin(), r2.begin() + cut2), tail2(r2.begin() + cut2, r2.end());
  if (!reversed) {
    head1.insert(head1.end(), tail2.begin(), tail2.end());
    head2.insert(head2.end(), tail1.begin(), tail1.end());
    s_->setRoute(ru, std::move(head1));
    s_->setRoute(rv, std::move(head2));
  } else {
    head1.insert(head1.end(), head2.rbegin(), head2.rend());
    std::vector<int> second(tail1.rbegin(), tail1.rend());
    second.insert(second.end(), tail2.begin(), tail2.end());
    s_->setRoute(ru, std::move(head1));
    s_->setRoute(rv, std::move(second));
  }
  stamp(ru);
  stamp(rv);
  ++stats_.twoOptStar;
}

}  // namespace ails::solver

#include "solver/search/LocalSearch.h"

#include "solver/Recreate.h"
#include "solver/search/OrOpt.h"
#include "solver/search/Relocate.h"
#include "solver/search/Swap.h"
#include "solver/search/TwoOpt.h"

#include <algorithm>

namespace ails::solver {

LocalSearch::LocalSearch(const Instance& instance, const NeighbourLists& neighbours, const AilsParams& params)
    : instance_(&instance),
      neighbours_(&neighbours),
      varphi_(std::min(params.varphi, neighbours.k())),
      scope_(params.searchScope),
      choice_(params.moveChoice),
      swapStarRule_(params.swapStar),
      orOpt_(params.orOpt == OrOptRule::On),
      intraAfterInter_(params.intraRoute == IntraRouteRule::AfterInterRoute),
      depotNear_(params.depotMoves == DepotMovesRule::On ? depotAmongNearest(instance, neighbours, varphi_)
                                                         : std::vector<char>{}),
      context_(instance),
      swapStar_(instance, neighbours, varphi_, params.swapStar == SwapStarRule::Granular),
      feasibilityFirst_(params.repair == RepairRule::Ails2Phase),
      feasibility_(instance, neighbours, varphi_),
      adaptiveWeight_(params.repairWeight == RepairWeight::Adaptive),
      nodeTested_(instance.numNodes(), 0),
      rank_(instance.numNodes(), 0),
      candidateMark_(instance.numNodes(), 0),
      isSwapStarSeed_(instance.numNodes(), 0) {
  // Reverse granular neighbourhoods, in compressed rows.
  reverseStart_.assign(instance.numNodes() + 1, 0);
  for (int u = 1; u < instance.numNodes(); ++u)
    for (int k = 0; k < varphi_; ++k) ++reverseStart_[neighbours.of(u)[k] + 1];
  for (int v = 0; v < instance.numNodes(); ++v) reverseStart_[v + 1] += reverseStart_[v];
  reverse_.resize(reverseStart_.back());
  std::vector<int> fill(reverseStart_.begin(), reverseStart_.end() - 1);
  for (int u = 1; u < instance.numNodes(); ++u)
    for (int k = 0; k < varphi_; ++k) reverse_[fill[neighbours.of(u)[k]]++] = u;

  // One unit of excess must outweigh any distance a move can save (at most
  // six edges change, none longer than twice the farthest customer).
  double farthest = 0;
  for (int i = 1; i < instance.numNodes(); ++i) farthest = std::max(farthest, instance.dist(0, i));
  lexicographicWeight_ = 20.0 * farthest + 1.0;
  // The repair starts with HGS-CVRP's initial penalty, the longest distance per
  // unit of the largest demand, so that over-capacity is first removed where
  // it is cheap; the weight then grows a hundredfold while excess remains.
  int largestDemand = 1;
  double longest = 0;
  for (int i = 1; i < instance.numNodes(); ++i) {
    largestDemand = std::max(largestDemand, instance.demand(i));
    for (int k = 0; k < neighbours.k(); ++k) longest = std::max(longest, instance.dist(i, neighbours.of(i)[k]));
  }
  initialWeight_ = params.repairWeight == RepairWeight::Lexicographic
                       ? lexicographicWeight_
                       : std::clamp(std::max(longest, farthest) / largestDemand, 0.1, lexicographicWeight_);
  context_.setExcessWeight(lexicographicWeight_);
}

double LocalSearch::objective(const WorkingSolution& s) const {
  return s.cost() + context_.excessWeight() * static_cast<double>(s.excess());
}

void LocalSearch::attach(WorkingSolution& solution) {
  context_.bind(solution);
  base_ = ++clock_;
  routeStamp_.resize(solution.numRoutes());
  for (int r = 0; r < solution.numRoutes(); ++r) routeStamp_[r] = solution.touched()[r] ? ++clock_ : base_;
  lastSwapStarPhase_ = base_;
  context_.setExcessWeight(lexicographicWeight_);
}

void LocalSearch::run(WorkingSolution& solution, Random& random) {
  bool hasEmpty = false;
  for (int r = 0; r < solution.numRoutes(); ++r) hasEmpty |= solution.routeSize(r) == 0;
  if (!hasEmpty) solution.addEmptyRoute();
  if (feasibilityFirst_ && solution.excess() > 0) {
    context_.bind(solution);
    stats_.feasibilityPhase += feasibility_.run(context_, twoOptStar_);
  }
  attach(solution);
  const bool startsOverCapacity = solution.excess() > 0;
  if (startsOverCapacity) context_.setExcessWeight(initialWeight_);
  bool firstDescent = true;

  if (scope_ == SearchScope::ChangedRoutes) {
    order_.clear();
    for (int u = 1; u < instance_->numNodes(); ++u)
      if (solution.contains(u)) order_.push_back(u);
    shuffle(order_, random);
    for (int i = 0; i < static_cast<int>(order_.size()); ++i) rank_[order_[i]] = i;
  }

  // Node moves until none improves, then SWAP*; a new route only when the
  // solution is still over capacity after both (as AILS-II's feasibility
  // phase does), since opening one reshapes much of the solution.
  std::int64_t passStart = base_;
  clearSwapStarSeeds();
  for (;;) {
    collectCandidates(passStart, random);
    passStart = clock_;
    if (swapStarFromSeeds()) addSwapStarSeeds(candidates_);
    bool improved = false;
    for (int u : candidates_) improved |= improveNode(u);
    if (improved || (swapStarRule_ != SwapStarRule::Off && swapStarPhase())) continue;
    if (startsOverCapacity && firstDescent) adaptWeight(s().excess() == 0);
    firstDescent = false;
    if (s().excess() == 0) break;
    if (context_.excessWeight() < lexicographicWeight_) {
      context_.setExcessWeight(std::min(lexicographicWeight_, 100 * context_.excessWeight()));
      for (int r = 0; r < s().numRoutes(); ++r)
        if (s().routeLoad(r) > instance_->capacity()) {
          stamp(r);
          s().markRouteChanged(r);
        }
      continue;
    }
    if (!openRouteForExcess()) break;
  }
  solution.removeEmptyRoutes();
  solution.clearTouched();
}

// HGS-CVRP's penalty management: every 100 repairs, the starting weight grows
// by 1.2 when fewer than 15 % of first descents ended feasible and shrinks by
// 0.85 when more than 25 % did.
void LocalSearch::adaptWeight(bool feasible) {
  if (!adaptiveWeight_) return;
  feasibleDescents_ += feasible;
  if (++descents_ < 100) return;
  const double fraction = feasibleDescents_ / static_cast<double>(descents_);
  if (fraction < 0.15) initialWeight_ = std::min(lexicographicWeight_, 1.2 * initialWeight_);
  if (fraction > 0.25) initialWeight_ = std::max(0.1, 0.85 * initialWeight_);
  descents_ = feasibleDescents_ = 0;
}

// Route scope: the customers of routes changed since `since` and those that
// have one of them among their varphi nearest (nobody else can have an
// improving move), in the run's random order. Node scope: the customers whose
// neighbours changed since the last pass, in a random order.
void LocalSearch::collectCandidates(std::int64_t since, Random& random) {
  candidates_.clear();
  if (scope_ == SearchScope::ChangedNodes) {
    for (int u : s().changedNodes())
      if (s().contains(u)) candidates_.push_back(u);
    s().clearChangedNodes();
    shuffle(candidates_, random);
    return;
  }
  ++candidateEpoch_;
  auto add = [&](int w) {
    if (candidateMark_[w] == candidateEpoch_) return;
    candidateMark_[w] = candidateEpoch_;
    candidates_.push_back(w);
  };
  for (int r = 0; r < s().numRoutes(); ++r) {
    if (routeStamp_[r] <= since) continue;
    for (int w : s().route(r)) {
      add(w);
      for (int i = reverseStart_[w]; i < reverseStart_[w + 1]; ++i) add(reverse_[i]);
    }
  }
  std::sort(candidates_.begin(), candidates_.end(), [&](int a, int b) { return rank_[a] < rank_[b]; });
}

// The moves of u with its neighbour v in AILS's order: relocations, swap,
// 2-opt, then the 2-opt* variants, and under OrOptRule::On the strings of two
// and three from u. With `firstOnly` the first improving one,
// otherwise the best.
LocalSearch::NodeMove LocalSearch::pairMove(const Endpoint& U, int v, bool firstOnly) const {
  const MoveContext& c = context_;
  const Endpoint V = c.endpoint(v);
  const Gap afterV{v, V.succ, V.route, V.loadThrough, V.toSucc};
  const bool vFirst = V.pred == 0;
  const Gap start{0, v, V.route, 0, V.toPred};
  NodeMove best;
  auto found = [&](double delta, MoveKind kind, int after, bool reversed, int last = 0) {
    if (delta < best.delta) best = {delta, kind, after, V.route, reversed, last};
    return firstOnly && best.delta < -kImprovement;
  };
  if (found(relocateCost(c, U, afterV), MoveKind::Relocate, v, false)) return best;
  if (vFirst && found(relocateCost(c, U, start), MoveKind::Relocate, 0, false)) return best;
  if (found(swapCost(c, U, V), MoveKind::Swap, v, false)) return best;
  if (found(twoOptCost(c, U, V), MoveKind::TwoOpt, v, false)) return best;
  for (bool reversed : {false, true})
    if (found(twoOptStarCost(c, U, afterV, reversed), MoveKind::TwoOptStar, v, reversed)) return best;
  if (vFirst)
    for (bool reversed : {false, true})
      if (found(twoOptStarCost(c, U, start, reversed), MoveKind::TwoOptStar, 0, reversed)) return best;
  if (!orOpt_) return best;
  for (int length : {2, 3}) {
    const int last = orOptLast(c, U.node, length);
    if (!last) break;
    for (bool reversed : {false, true}) {
      if (found(orOptCost(c, U, last, afterV, reversed), MoveKind::OrOpt, v, reversed, last)) return best;
      if (vFirst && found(orOptCost(c, U, last, start, reversed), MoveKind::OrOpt, 0, reversed, last)) return best;
    }
  }
  return best;
}

void LocalSearch::apply(int u, const NodeMove& m) {
  const int ru = s().routeOf(u);
  switch (m.kind) {
    case MoveKind::Relocate:
      applyRelocate(context_, u, m.after, m.route);
      ++stats_.relocate;
      break;
    case MoveKind::Swap:
      applySwap(context_, u, m.after);
      ++stats_.swap;
      break;
    case MoveKind::TwoOpt:
      applyTwoOpt(context_, u, m.after);
      ++stats_.twoOpt;
      break;
    case MoveKind::TwoOptStar:
      twoOptStar_.apply(context_, u, m.after, m.route, m.reversed);
      ++stats_.twoOptStar;
      break;
    case MoveKind::OrOpt:
      applyOrOpt(context_, u, m.last, m.after, m.route, m.reversed);
      ++stats_.orOpt;
      break;
  }
  stamp(ru);
  stamp(m.route);
  if (intraAfterInter_ && ru != m.route) {
    descendWithinRoute(ru);
    descendWithinRoute(m.route);
  }
}

// IntraRouteRule::AfterInterRoute, AILS-II's IntraLocalSearch: the best move
// inside route r (relocate, swap, 2-opt, Or-opt when on, of a customer with
// one of its varphi nearest on the route) applied until none improves.
void LocalSearch::descendWithinRoute(int r) {
  for (;;) {
    NodeMove best;
    int mover = 0;
    for (int u : s().route(r)) {
      const Endpoint U = context_.endpoint(u);
      const int* ring = neighbours_->of(u);
      for (int k = 0; k < varphi_; ++k)
        if (s().routeOf(ring[k]) == r)
          if (const NodeMove move = pairMove(U, ring[k], false); move.delta < best.delta) best = move, mover = u;
    }
    if (best.delta >= -kImprovement) return;
    apply(mover, best);
  }
}

// First improvement: each neighbour's first improving move is applied at
// once. Best per node: the best move over all neighbours, until none improves.
bool LocalSearch::improveNode(int u) {
  const std::int64_t lastTested = std::max(nodeTested_[u], base_);
  nodeTested_[u] = clock_;
  const int* ring = neighbours_->of(u);
  const bool firstOnly = choice_ == MoveChoice::First;
  bool improved = false;
  for (bool again = true; again;) {
    again = false;
    Endpoint U = context_.endpoint(u);
    NodeMove best;
    for (int k = 0; k < varphi_; ++k) {
      const int v = ring[k];
      if (routeStamp_[U.route] <= lastTested && routeStamp_[s().routeOf(v)] <= lastTested) continue;
      const NodeMove move = pairMove(U, v, firstOnly);
      if (move.delta >= -kImprovement) continue;
      if (!firstOnly) {
        if (move.delta < best.delta) best = move;
        continue;
      }
      apply(u, move);
      improved = true;
      U = context_.endpoint(u);
    }
    if (best.delta < -kImprovement) {
      apply(u, best);
      improved = again = true;
    }
  }
  if (!depotNear_.empty() && depotNear_[u]) improved |= improveToRouteStarts(u, lastTested);
  return improved;
}

// DepotMovesRule::On: u (or the tail after it, by 2-opt*) to the start of each
// other non-empty route (the empty one is kept for openRouteForExcess), the
// best of the three moves at each start applied if it improves, skipping
// routes unchanged since u was tested.
bool LocalSearch::improveToRouteStarts(int u, std::int64_t lastTested) {
  bool improved = false;
  Endpoint U = context_.endpoint(u);
  for (int r = 0; r < s().numRoutes(); ++r) {
    if (r == U.route || s().routeSize(r) == 0) continue;
    if (routeStamp_[U.route] <= lastTested && routeStamp_[r] <= lastTested) continue;
    const Gap start = context_.routeStart(r);
    NodeMove move{relocateCost(context_, U, start), MoveKind::Relocate, 0, r, false};
    for (bool reversed : {false, true})
      if (const double delta = twoOptStarCost(context_, U, start, reversed); delta < move.delta)
        move = {delta, MoveKind::TwoOptStar, 0, r, reversed};
    if (move.delta >= -kImprovement) continue;
    apply(u, move);
    improved = true;
    U = context_.endpoint(u);
  }
  return improved;
}

// Moves the customer of an overloaded route whose move to an empty route is cheapest.
bool LocalSearch::openRouteForExcess() {
  int empty = -1;
  for (int r = s().numRoutes() - 1; r >= 0 && empty < 0; --r)
    if (s().routeSize(r) == 0) empty = r;
  if (empty < 0) return false;
  double bestDelta = -kImprovement;
  int best = 0;
  const Gap start = context_.routeStart(empty);
  for (int r = 0; r < s().numRoutes(); ++r) {
    if (s().routeLoad(r) <= instance_->capacity()) continue;
    for (int u : s().route(r)) {
      const double delta = relocateCost(context_, context_.endpoint(u), start);
      if (delta < bestDelta) bestDelta = delta, best = u;
    }
  }
  if (best == 0) return false;
  const int from = s().routeOf(best);
  applyRelocate(context_, best, 0, empty);
  ++stats_.relocate;
  stamp(from);
  stamp(empty);
  s().addEmptyRoute();
  routeStamp_.push_back(++clock_);
  return true;
}

void LocalSearch::addSwapStarSeeds(const std::vector<int>& customers) {
  for (int u : customers) {
    if (isSwapStarSeed_[u]) continue;
    isSwapStarSeed_[u] = 1;
    swapStarSeeds_.push_back(u);
  }
}

void LocalSearch::clearSwapStarSeeds() {
  for (int u : swapStarSeeds_) isSwapStarSeed_[u] = 0;
  swapStarSeeds_.clear();
}

// Tries the routes changed since the previous phase against the routes they
// are linked to by a neighbour; true if some move improved. Under
// SwapStarRule::Nodes, the routes holding a seed against those linked to a
// seed, with pairs from the seeds only, unless the two routes are so short
// that all their pairs are no more than the seeds' neighbour pairs.
bool LocalSearch::swapStarPhase() {
  swapStar_.beginPhase();
  const std::int64_t since = lastSwapStarPhase_;
  lastSwapStarPhase_ = clock_;
  const bool fromSeeds = swapStarFromSeeds();
  if (fromSeeds) {
    routeSeeds_.assign(s().numRoutes(), 0);
    for (int u : swapStarSeeds_)
      if (s().contains(u)) ++routeSeeds_[s().routeOf(u)];
  }
  auto changed = [&](int r) { return fromSeeds ? routeSeeds_[r] > 0 : routeStamp_[r] > since; };
  auto seedsFor = [&](int r1, int r2) -> const std::vector<char>* {
    if (!fromSeeds) return nullptr;
    if (swapStarRule_ == SwapStarRule::Seeds) return &isSwapStarSeed_;
    const long long allPairs = static_cast<long long>(s().routeSize(r1)) * s().routeSize(r2);
    const long long seedPairs = static_cast<long long>(routeSeeds_[r1] + routeSeeds_[r2]) * varphi_;
    return allPairs <= seedPairs ? nullptr : &isSwapStarSeed_;
  };
  // The route pairs a changed route's customers (or seeds) link by a
  // neighbour, each once whichever side linked it. Each changed route lists
  // its partners once (marked with its own number + 1), so the sort only has
  // to drop the pairs linked from both sides.
  routePairs_.clear();
  pairMark_.assign(s().numRoutes(), 0);
  for (int r1 = 0; r1 < s().numRoutes(); ++r1) {
    if (!changed(r1)) continue;
    for (int u : s().route(r1)) {
      if (fromSeeds && !isSwapStarSeed_[u]) continue;
      const int* ring = neighbours_->of(u);
      for (int k = 0; k < varphi_; ++k) {
        const int r2 = s().routeOf(ring[k]);
        if (r2 == r1 || pairMark_[r2] == r1 + 1) continue;
        pairMark_[r2] = r1 + 1;
        routePairs_.emplace_back(std::min(r1, r2), std::max(r1, r2));
      }
    }
  }
  std::sort(routePairs_.begin(), routePairs_.end());
  routePairs_.erase(std::unique(routePairs_.begin(), routePairs_.end()), routePairs_.end());
  bool improved = false;
  for (const auto& [r1, r2] : routePairs_) {
    if (!swapStar_.sectorsOverlap(context_, r1, r2)) continue;
    if (swapStar_.improve(context_, r1, r2, seedsFor(r1, r2)) < 0) {
      ++stats_.swapStar;
      stamp(r1);
      stamp(r2);
      improved = true;
      if (intraAfterInter_) {
        descendWithinRoute(r1);
        descendWithinRoute(r2);
      }
    }
  }
  if (fromSeeds) clearSwapStarSeeds();
  return improved;
}

}  // namespace ails::solver

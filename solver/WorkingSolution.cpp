#include "solver/WorkingSolution.h"

#include <algorithm>
#include <cassert>

namespace ails::solver {

WorkingSolution::WorkingSolution(const Instance& instance)
    : instance_(&instance),
      routeOf_(instance.numNodes(), -1),
      position_(instance.numNodes(), -1),
      pred_(instance.numNodes(), 0),
      succ_(instance.numNodes(), 0),
      loadThrough_(instance.numNodes(), 0),
      costThrough_(instance.numNodes(), 0.0),
      isChanged_(instance.numNodes(), 0),
      startPred_(instance.numNodes(), 0),
      startSucc_(instance.numNodes(), 0) {}

int WorkingSolution::numNonEmptyRoutes() const {
  return static_cast<int>(std::count_if(routes_.begin(), routes_.end(), [](const auto& r) { return !r.empty(); }));
}

double WorkingSolution::cost() const {
  double total = 0;
  for (double c : routeCost_) total += c;
  return total;
}

long long WorkingSolution::excess() const {
  long long total = 0;
  for (int load : routeLoad_) total += std::max(0, load - instance_->capacity());
  return total;
}

int WorkingSolution::unroutedCount() const {
  int count = 0;
  for (int u = 1; u < instance_->numNodes(); ++u) count += routeOf_[u] < 0;
  return count;
}

void WorkingSolution::refreshRoute(int r, int from) {
  const auto& nodes = routes_[r];
  const Instance& inst = *instance_;
  const int size = static_cast<int>(nodes.size());
  // The node before `from` gets a new successor, so the walk starts there.
  const int start = std::max(0, std::min(from, size) - 1);
  int previous = start ? nodes[start - 1] : 0;
  int load = start ? loadThrough_[previous] : 0;
  double cost = start ? costThrough_[previous] : 0.0;
  for (int p = start; p < size; ++p) {
    const int u = nodes[p];
    const int next = p + 1 < size ? nodes[p + 1] : 0;
    if (pred_[u] != previous || succ_[u] != next) markChanged(u);
    routeOf_[u] = r;
    position_[u] = p;
    pred_[u] = previous;
    succ_[u] = next;
    load += inst.demand(u);
    loadThrough_[u] = load;
    cost += inst.dist(previous, u);
    costThrough_[u] = cost;
    previous = u;
  }
  cost += inst.dist(previous, 0);
  routeLoad_[r] = load;
  routeCost_[r] = nodes.empty() ? 0.0 : cost;
  routeSize_[r] = static_cast<int>(nodes.size());
  routeFirst_[r] = nodes.empty() ? 0 : nodes.front();
  touched_[r] = 1;
}

void WorkingSolution::remove(int u) {
  const int r = routeOf_[u];
  assert(r >= 0);
  save(r);
  markChanged(u);
  auto& nodes = routes_[r];
  const int position = position_[u];
  nodes.erase(nodes.begin() + position);
  routeOf_[u] = -1;
  position_[u] = -1;
  pred_[u] = succ_[u] = 0;
  refreshRoute(r, position);
}

void WorkingSolution::insertAt(int u, int r, int position) {
  assert(routeOf_[u] < 0);
  save(r);
  auto& nodes = routes_[r];
  nodes.insert(nodes.begin() + position, u);
  refreshRoute(r, position);
}

int WorkingSolution::addEmptyRoute() {
  save(numRoutes());
  routes_.emplace_back();
  routeLoad_.push_back(0);
  routeSize_.push_back(0);
  routeFirst_.push_back(0);
  routeCost_.push_back(0.0);
  touched_.push_back(1);
  return numRoutes() - 1;
}

void WorkingSolution::removeEmptyRoutes() {
  int kept = 0;
  for (int r = 0; r < numRoutes(); ++r) {
    if (routes_[r].empty()) continue;
    if (kept != r) {
      save(kept);
      save(r);
      std::swap(routes_[kept], routes_[r]);
      routeLoad_[kept] = routeLoad_[r];
      routeSize_[kept] = routeSize_[r];
      routeFirst_[kept] = routeFirst_[r];
      routeCost_[kept] = routeCost_[r];
      touched_[kept] = touched_[r];
      for (int u : routes_[kept]) routeOf_[u] = kept;
    }
    ++kept;
  }
  for (int r = kept; r < numRoutes(); ++r) save(r);
  routes_.resize(kept);
  routeLoad_.resize(kept);
  routeSize_.resize(kept);
  routeFirst_.resize(kept);
  routeCost_.resize(kept);
  touched_.resize(kept);
}

void WorkingSolution::setRoute(int r, std::vector<int> nodes) {
  save(r);
  routes_[r] = std::move(nodes);
  refreshRoute(r);
}

void WorkingSolution::markAllTouched() {
  std::fill(touched_.begin(), touched_.end(), 1);
  for (int r = 0; r < numRoutes(); ++r) markRouteChanged(r);
}

void WorkingSolution::markRouteChanged(int r) {
  for (int u : routes_[r]) markChanged(u);
}
void WorkingSolution::clearTouched() { std::fill(touched_.begin(), touched_.end(), 0); }

Solution WorkingSolution::toSolution() const {
  Solution s;
  for (const auto& nodes : routes_)
    if (!nodes.empty()) s.routes.push_back(nodes);
  return s;
}

void WorkingSolution::assign(const Solution& solution) {
  journaling_ = false;
  saved_.clear();
  routes_.clear();
  routeLoad_.clear();
  routeSize_.clear();
  routeFirst_.clear();
  routeCost_.clear();
  touched_.clear();
  std::fill(routeOf_.begin(), routeOf_.end(), -1);
  for (const auto& nodes : solution.routes) {
    if (nodes.empty()) continue;
    const int r = addEmptyRoute();
    setRoute(r, nodes);
  }
}

void WorkingSolution::markChanged(int u) {
  if (isChanged_[u]) return;
  isChanged_[u] = 1;
  changed_.push_back(u);
}

void WorkingSolution::clearChangedNodes() {
  for (int u : changed_) isChanged_[u] = 0;
  changed_.clear();
}

void WorkingSolution::beginJournal() {
  journaling_ = true;
  ++journal_;
  journalRoutes_ = numRoutes();
  saved_.clear();
  clearTouched();
}

void WorkingSolution::save(int r) {
  if (!journaling_) return;
  if (static_cast<int>(savedIn_.size()) <= r) savedIn_.resize(r + 1, 0);
  if (savedIn_[r] == journal_) return;
  savedIn_[r] = journal_;
  // A slot made after the journal began has nothing to restore: rollBack drops it.
  assert(r >= journalRoutes_ || r < numRoutes());
  if (r < journalRoutes_) saved_.push_back({r, routes_[r]});
}

void WorkingSolution::rollBack() {
  journaling_ = false;
  const auto k = static_cast<std::size_t>(journalRoutes_);
  routes_.resize(k);
  routeLoad_.resize(k);
  routeSize_.resize(k);
  routeFirst_.resize(k);
  routeCost_.resize(k);
  touched_.resize(k);
  for (SavedRoute& saved : saved_) routes_[saved.slot] = std::move(saved.nodes);
  for (const SavedRoute& saved : saved_) refreshRoute(saved.slot);
  saved_.clear();
}

int WorkingSolution::edgeDistanceToJournalStart() {
  // Every customer of a changed route was, at the journal's start, in a saved one.
  for (const SavedRoute& saved : saved_) {
    int previous = 0;
    for (int u : saved.nodes) {
      startPred_[u] = previous;
      if (previous) startSucc_[previous] = u;
      previous = u;
    }
    if (previous) startSucc_[previous] = 0;
  }
  int distance = 0;
  for (int r = 0; r < numRoutes(); ++r) {
    if (r >= static_cast<int>(savedIn_.size()) || savedIn_[r] != journal_) continue;
    for (int u : routes_[r]) {
      const int next = succ_[u];
      if (startSucc_[u] != next && startPred_[u] != next) ++distance;
      if (pred_[u] == 0 && startSucc_[u] != 0 && startPred_[u] != 0) ++distance;
    }
  }
  return distance;
}

int WorkingSolution::edgeDistance(const WorkingSolution& other) const {
  int distance = 0;
  for (int u = 1; u < instance_->numNodes(); ++u) {
    if (routeOf_[u] < 0) continue;
    const int next = succ_[u];
    if (other.succ_[u] != next && other.pred_[u] != next) ++distance;
    if (pred_[u] == 0 && other.succ_[u] != 0 && other.pred_[u] != 0) ++distance;
  }
  return distance;
}

}  // namespace ails::solver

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
      loadThrough_(instance.numNodes(), 0) {}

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

void WorkingSolution::refreshRoute(int r) {
  const auto& nodes = routes_[r];
  const Instance& inst = *instance_;
  int load = 0, previous = 0;
  double cost = 0;
  for (int p = 0; p < static_cast<int>(nodes.size()); ++p) {
    const int u = nodes[p];
    routeOf_[u] = r;
    position_[u] = p;
    pred_[u] = previous;
    if (previous != 0) succ_[previous] = u;
    load += inst.demand(u);
    loadThrough_[u] = load;
    cost += inst.dist(previous, u);
    previous = u;
  }
  if (previous != 0) succ_[previous] = 0;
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
  auto& nodes = routes_[r];
  nodes.erase(nodes.begin() + position_[u]);
  routeOf_[u] = -1;
  position_[u] = -1;
  pred_[u] = succ_[u] = 0;
  refreshRoute(r);
}

void WorkingSolution::insertAt(int u, int r, int position) {
  assert(routeOf_[u] < 0);
  auto& nodes = routes_[r];
  nodes.insert(nodes.begin() + position, u);
  refreshRoute(r);
}

int WorkingSolution::addEmptyRoute() {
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
  routes_.resize(kept);
  routeLoad_.resize(kept);
  routeSize_.resize(kept);
  routeFirst_.resize(kept);
  routeCost_.resize(kept);
  touched_.resize(kept);
}

void WorkingSolution::setRoute(int r, std::vector<int> nodes) {
  routes_[r] = std::move(nodes);
  refreshRoute(r);
}

void WorkingSolution::markAllTouched() { std::fill(touched_.begin(), touched_.end(), 1); }
void WorkingSolution::clearTouched() { std::fill(touched_.begin(), touched_.end(), 0); }

Solution WorkingSolution::toSolution() const {
  Solution s;
  for (const auto& nodes : routes_)
    if (!nodes.empty()) s.routes.push_back(nodes);
  return s;
}

void WorkingSolution::assign(const Solution& solution) {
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

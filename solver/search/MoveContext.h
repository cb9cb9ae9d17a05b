#pragma once
// What every local-search operator reads: the solution being searched, its
// distances, and the weight of the capacity excess in the penalised objective
// (distance + weight x excess). Operators evaluate a move in O(1) from a
// customer's place in its route (an Endpoint) and an edge it could go into (a Gap).

#include "solver/Instance.h"
#include "solver/WorkingSolution.h"

#include <limits>

namespace ails::solver {

// A move that is impossible, or one an operator's distance-only bound shows cannot improve.
inline constexpr double kNoMove = std::numeric_limits<double>::infinity();
// Smallest change that counts as an improvement.
inline constexpr double kImprovement = 1e-7;

// A customer's place in its route, read once and shared by the evaluations.
struct Endpoint {
  int node, route, pred, succ, loadThrough;
  double toPred, toSucc, bypass;  // d(pred, node), d(node, succ), d(pred, succ)
};

// An edge of a route into which a customer can go: after `after` (0: the depot).
struct Gap {
  int after, before, route, loadThrough;
  double length;
};

// The loads of a move's two routes, before and after it.
struct LoadChange {
  int load1, newLoad1, load2, newLoad2;
};

// What a move between two routes does: its distance change and its loads.
struct InterRouteChange {
  double distance;
  LoadChange loads;
};

class MoveContext {
 public:
  explicit MoveContext(const Instance& instance) : instance_(&instance), capacity_(instance.capacity()) {}

  void bind(WorkingSolution& solution) { s_ = &solution; }
  WorkingSolution& solution() const { return *s_; }
  const Instance& instance() const { return *instance_; }

  double d(int i, int j) const { return instance_->dist(i, j); }
  int demand(int u) const { return instance_->demand(u); }
  double excessWeight() const { return excessWeight_; }
  void setExcessWeight(double weight) { excessWeight_ = weight; }
  double penalty(int load) const { return load > capacity_ ? excessWeight_ * (load - capacity_) : 0.0; }
  // The penalty of route r as it is.
  double routePenalty(int r) const { return penalty(s_->routeLoad(r)); }
  // The objective's change when two routes' loads change from (l1, l2) to (n1, n2).
  double penaltyChange(int l1, int n1, int l2, int n2) const {
    return penalty(n1) - penalty(l1) + penalty(n2) - penalty(l2);
  }
  // The objective's change of an inter-route move, or kNoMove when HGS-CVRP's
  // bound shows it cannot improve: the penalties can fall by at most what the
  // two routes pay now.
  double price(const InterRouteChange& m) const {
    const LoadChange& l = m.loads;
    if (m.distance >= penalty(l.load1) + penalty(l.load2)) return kNoMove;
    return m.distance + penaltyChange(l.load1, l.newLoad1, l.load2, l.newLoad2);
  }
  int firstOf(int r) const { return s_->routeSize(r) ? s_->route(r).front() : 0; }

  Endpoint endpoint(int u) const {
    const int p = s_->pred(u), x = s_->succ(u);
    return {u, s_->routeOf(u), p, x, s_->loadThrough(u), d(p, u), d(u, x), d(p, x)};
  }
  Gap gapAfter(int v) const {
    const int y = s_->succ(v);
    return {v, y, s_->routeOf(v), s_->loadThrough(v), d(v, y)};
  }
  Gap routeStart(int r) const {
    const int y = firstOf(r);
    return {0, y, r, 0, d(0, y)};
  }
  // After v, or at the start of route r when v is the depot.
  Gap gapAfter(int v, int r) const { return v ? gapAfter(v) : routeStart(r); }

 private:
  const Instance* instance_;
  int capacity_;
  double excessWeight_ = 0;
  WorkingSolution* s_ = nullptr;
};

}  // namespace ails::solver

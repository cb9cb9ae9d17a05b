#pragma once
// The solution the search mutates: routes as customer vectors plus flat
// per-node arrays (route, position, predecessor, successor, load prefix) that
// make every local-search move evaluation O(1). Node 0, the depot, has no
// entries of its own: a predecessor or successor of 0 means "the depot".

#include "solver/Instance.h"
#include "solver/Solution.h"

#include <cstdint>
#include <vector>

namespace ails::solver {

class WorkingSolution {
 public:
  explicit WorkingSolution(const Instance& instance);

  const Instance& instance() const { return *instance_; }
  int numRoutes() const { return static_cast<int>(routes_.size()); }
  int numNonEmptyRoutes() const;
  const std::vector<int>& route(int r) const { return routes_[r]; }
  int routeLoad(int r) const { return routeLoad_[r]; }
  int routeSize(int r) const { return static_cast<int>(routes_[r].size()); }

  bool contains(int u) const { return routeOf_[u] >= 0; }
  int routeOf(int u) const { return routeOf_[u]; }
  int position(int u) const { return position_[u]; }
  int pred(int u) const { return pred_[u]; }
  int succ(int u) const { return succ_[u]; }
  // Load of u's route from its start through u.
  int loadThrough(int u) const { return loadThrough_[u]; }

  // Flat arrays for the ruin-heuristic view (index by node or route).
  const int* predArray() const { return pred_.data(); }
  const int* succArray() const { return succ_.data(); }
  const int* routeOfArray() const { return routeOf_.data(); }
  const int* routeLoadArray() const { return routeLoad_.data(); }
  const int* routeSizeArray() const { return routeSize_.data(); }
  const int* routeFirstArray() const { return routeFirst_.data(); }
  const int* positionArray() const { return position_.data(); }

  double cost() const;
  // Total load over capacity, summed over routes.
  long long excess() const;
  int unroutedCount() const;

  // Mutations keep the per-node arrays of the touched routes up to date and
  // mark those routes as touched (read and cleared by the local search).
  void remove(int u);
  void insertAt(int u, int r, int position);
  // After `after` in route r, or first in r when `after` is the depot (0).
  void insertAfter(int u, int r, int after) { insertAt(u, r, after ? position_[after] + 1 : 0); }
  int addEmptyRoute();
  void removeEmptyRoutes();
  void setRoute(int r, std::vector<int> nodes);
  std::vector<int>& mutableRoute(int r) {
    save(r);
    return routes_[r];
  }
  // After editing mutableRoute(r) from position `from` on (the nodes before it
  // unchanged): O(route length - from), so a move pays for the part it changed.
  void refreshRoute(int r, int from = 0);

  const std::vector<char>& touched() const { return touched_; }
  // Every route touched and every customer changed: a solution searched from scratch.
  void markAllTouched();
  void clearTouched();

  // Customers removed, or whose predecessor or successor changed, since the
  // last clearChangedNodes(): where a local search can find a new move.
  const std::vector<int>& changedNodes() const { return changed_; }
  void clearChangedNodes();
  void markRouteChanged(int r);

  // An undo log of whole routes: after beginJournal() every route is saved
  // before its first change, so that rollBack() restores the solution as it
  // was in time proportional to the changed routes (AILS keeps one solution
  // and undoes a rejected iteration instead of copying the reference).
  void beginJournal();
  void rollBack();
  // |E(this) \ E(journal start)|, from the changed routes only.
  int edgeDistanceToJournalStart();

  Solution toSolution() const;
  void assign(const Solution& solution);

  // |E(this) \ E(other)|, AILS's edge distance between two solutions.
  int edgeDistance(const WorkingSolution& other) const;

 private:
  const Instance* instance_;
  std::vector<std::vector<int>> routes_;
  std::vector<int> routeLoad_, routeSize_, routeFirst_;
  std::vector<double> routeCost_;
  std::vector<char> touched_;
  std::vector<int> routeOf_, position_, pred_, succ_, loadThrough_;
  std::vector<double> costThrough_;  // distance from the depot along the route through u

  void markChanged(int u);
  std::vector<int> changed_;
  std::vector<char> isChanged_;

  // Called before a route slot changes (its content, or its existence).
  void save(int r);
  struct SavedRoute {
    int slot;
    std::vector<int> nodes;
  };
  bool journaling_ = false;
  int journalRoutes_ = 0;  // number of routes when the journal began
  std::vector<SavedRoute> saved_;
  std::vector<std::int64_t> savedIn_;  // per slot: the journal that saved it
  std::int64_t journal_ = 0;
  std::vector<int> startPred_, startSucc_;  // scratch for the edge distance
};

}  // namespace ails::solver

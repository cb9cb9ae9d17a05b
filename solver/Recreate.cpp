#include "solver/Recreate.h"

namespace ails::solver {

void shuffle(std::vector<int>& items, Random& random) {
  for (int i = static_cast<int>(items.size()) - 1; i > 0; --i) std::swap(items[i], items[random.below(i + 1)]);
}

Recreate::Recreate(const NeighbourLists& neighbours, int varphi) : neighbours_(&neighbours), varphi_(varphi) {}

void Recreate::insertAll(WorkingSolution& solution, std::vector<int>& customers, InsertionRule rule, Random& random) {
  shuffle(customers, random);
  const int limit = rule == InsertionRule::Distance ? 1 : varphi_;
  for (int u : customers) insertOne(solution, u, limit);
}

void offerInsertionsAround(const WorkingSolution& s, int u, int v, InsertionChoice& best) {
  const Instance& inst = s.instance();
  const int next = s.succ(v), prev = s.pred(v);
  const double after = inst.dist(v, u) + inst.dist(u, next) - inst.dist(v, next);
  const double before = inst.dist(prev, u) + inst.dist(u, v) - inst.dist(prev, v);
  if (after < best.cost) best = {after, s.routeOf(v), s.position(v) + 1};
  if (before < best.cost) best = {before, s.routeOf(v), s.position(v)};
}

void Recreate::insertOne(WorkingSolution& s, int u, int limit) {
  InsertionChoice best;
  const int* ring = neighbours_->of(u);
  int found = 0;
  for (int i = 0; i < neighbours_->k() && found < limit; ++i) {
    if (!s.contains(ring[i])) continue;
    offerInsertionsAround(s, u, ring[i], best);
    ++found;
  }
  if (found == 0) {
    for (int r = 0; r < s.numRoutes(); ++r)
      for (int v : s.route(r)) offerInsertionsAround(s, u, v, best);
  }
  if (best.route < 0) best = {0, s.addEmptyRoute(), 0};  // nothing is routed: open a route
  s.insertAt(u, best.route, best.position);
}

}  // namespace ails::solver

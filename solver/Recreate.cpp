#include "solver/Recreate.h"

#include <algorithm>

namespace ails::solver {
namespace {
constexpr int kBlinkPerMille = 10;  // SISR's beta = 0.01
}  // namespace

void shuffle(std::vector<int>& items, Random& random) {
  for (int i = static_cast<int>(items.size()) - 1; i > 0; --i) std::swap(items[i], items[random.below(i + 1)]);
}

Recreate::Recreate(const NeighbourLists& neighbours, int varphi, RecreateRule rule)
    : neighbours_(&neighbours), varphi_(varphi), rule_(rule) {}

void Recreate::insertAll(WorkingSolution& solution, std::vector<int>& customers, InsertionRule rule, Random& random) {
  if (rule_ == RecreateRule::Sisr) {
    sortSisr(solution.instance(), customers, random);
    for (int u : customers) insertOneSisr(solution, u, random);
    return;
  }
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

namespace ails::solver {

void Recreate::sortSisr(const Instance& inst, std::vector<int>& customers, Random& random) {
  shuffle(customers, random);  // also breaks the ties of the sorts below at random
  const int order = random.below(11);
  auto byKey = [&](auto key) {
    std::stable_sort(customers.begin(), customers.end(), [&](int a, int b) { return key(a) > key(b); });
  };
  if (order < 4) return;  // random
  if (order < 8) return byKey([&](int u) { return static_cast<double>(inst.demand(u)); });
  if (order < 10) return byKey([&](int u) { return inst.dist(0, u); });
  byKey([&](int u) { return -inst.dist(0, u); });
}

void Recreate::insertOneSisr(WorkingSolution& s, int u, Random& random) {
  const int q = s.instance().demand(u), capacity = s.instance().capacity();
  InsertionChoice withRoom, any;
  const int* ring = neighbours_->of(u);
  int found = 0;
  for (int i = 0; i < neighbours_->k() && found < varphi_; ++i) {
    const int v = ring[i];
    if (!s.contains(v)) continue;
    ++found;
    if (random.below(1000) < kBlinkPerMille) continue;
    InsertionChoice here;
    offerInsertionsAround(s, u, v, here);
    if (here.cost < any.cost) any = here;
    if (s.routeLoad(here.route) + q <= capacity && here.cost < withRoom.cost) withRoom = here;
  }
  InsertionChoice best = withRoom.route >= 0 ? withRoom : any;
  if (best.route < 0) {  // no routed neighbour, or all blinked: every position, without blinks
    for (int r = 0; r < s.numRoutes(); ++r)
      for (int v : s.route(r)) offerInsertionsAround(s, u, v, best);
  }
  if (best.route < 0) best = {0, s.addEmptyRoute(), 0};
  s.insertAt(u, best.route, best.position);
}

}  // namespace ails::solver

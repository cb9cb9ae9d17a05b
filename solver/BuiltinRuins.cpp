#include "solver/BuiltinRuins.h"

#include <algorithm>

namespace ails::solver {

namespace {

// Appends the centre's nearest customers until `selected` holds omega.
void takeNearest(const SolutionView& view, int centre, int omega, SelectionBuffer& selected) {
  const int* ring = view.neighbours->of(centre);
  const int k = view.neighbours->k();
  for (int i = 0; i < k && static_cast<int>(selected.size()) < omega; ++i) selected.push_back(ring[i]);
}

// Strings along routes until omega customers are taken, each after a random
// untaken start, wrapping over the depot. A string ends at its start, at omega,
// or (unless `jumpOverTaken`) at a taken customer, where a string that took
// nothing is its start alone.
void takeStrings(const SolutionView& view, int omega, bool jumpOverTaken, Random& random, std::vector<char>& taken,
                 SelectionBuffer& selected) {
  taken.assign(view.numCustomers + 1, 0);
  omega = std::min(omega, view.numCustomers);
  while (static_cast<int>(selected.size()) < omega) {
    int start = 1 + random.below(view.numCustomers);
    while (taken[start]) start = 1 + random.below(view.numCustomers);
    const int route = view.routeOf[start];
    const std::size_t before = selected.size();
    int node = start;
    do {
      node = view.succ[node];
      if (node == 0) node = view.routeFirst[route];
      if (taken[node]) {
        if (jumpOverTaken) continue;
        break;
      }
      taken[node] = 1;
      selected.push_back(node);
    } while (node != start && static_cast<int>(selected.size()) < omega);
    if (selected.size() == before) {
      taken[start] = 1;
      selected.push_back(start);
    }
  }
}

}  // namespace

int ConcentricRuin::select(const SolutionView& view, int omega, Random& random, SelectionBuffer& selected) {
  const int centre = 1 + random.below(view.numCustomers);
  selected.push_back(centre);
  takeNearest(view, centre, omega, selected);
  return 0;
}

int SequentialRuin::select(const SolutionView& view, int omega, Random& random, SelectionBuffer& selected) {
  takeStrings(view, omega, /*jumpOverTaken=*/false, random, taken_, selected);
  return 0;
}

int CentredConcentricRuin::select(const SolutionView& view, int omega, Random& random, SelectionBuffer& selected) {
  takeNearest(view, 1 + random.below(view.numCustomers), omega, selected);
  return 0;
}

int JumpingSequentialRuin::select(const SolutionView& view, int omega, Random& random, SelectionBuffer& selected) {
  takeStrings(view, omega, /*jumpOverTaken=*/true, random, taken_, selected);
  return 0;
}

namespace {
struct BuiltinRuin {
  const char* name;
  std::unique_ptr<RuinHeuristic> (*make)();
};
template <typename Ruin>
std::unique_ptr<RuinHeuristic> makeRuin() {
  return std::make_unique<Ruin>();
}
constexpr BuiltinRuin kBuiltinRuins[] = {{"concentric", makeRuin<ConcentricRuin>},
                                         {"sequential", makeRuin<SequentialRuin>},
                                         {"concentric-ails2", makeRuin<CentredConcentricRuin>},
                                         {"sequential-ails2", makeRuin<JumpingSequentialRuin>}};
}  // namespace

std::string builtinRuinNames() {
  std::string names;
  for (const BuiltinRuin& ruin : kBuiltinRuins) names += (names.empty() ? "" : ", ") + std::string(ruin.name);
  return names;
}

std::unique_ptr<RuinHeuristic> makeBuiltinRuin(const std::string& name) {
  for (const BuiltinRuin& ruin : kBuiltinRuins)
    if (name == ruin.name) return ruin.make();
  return nullptr;
}

}  // namespace ails::solver

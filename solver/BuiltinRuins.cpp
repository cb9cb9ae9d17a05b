#include "solver/BuiltinRuins.h"

#include <algorithm>

namespace ails::solver {

int ConcentricRuin::select(const SolutionView& view, int omega, Random& random, std::vector<int>& selected) {
  const int centre = 1 + random.below(view.numCustomers);
  selected.push_back(centre);
  const int* ring = view.neighbours->of(centre);
  const int k = view.neighbours->k();
  for (int i = 0; i < k && static_cast<int>(selected.size()) < omega; ++i) selected.push_back(ring[i]);
  return 0;
}

int SequentialRuin::select(const SolutionView& view, int omega, Random& random, std::vector<int>& selected) {
  taken_.assign(view.numCustomers + 1, 0);
  omega = std::min(omega, view.numCustomers);
  while (static_cast<int>(selected.size()) < omega) {
    int start = 1 + random.below(view.numCustomers);
    while (taken_[start]) start = 1 + random.below(view.numCustomers);
    // Walk forward from start, wrapping over the depot, until the string meets
    // start again, a taken customer, or omega is reached.
    const int route = view.routeOf[start];
    const std::size_t before = selected.size();
    int node = start;
    do {
      node = view.succ[node];
      if (node == 0) node = view.routeFirst[route];
      if (taken_[node]) break;
      taken_[node] = 1;
      selected.push_back(node);
    } while (node != start && static_cast<int>(selected.size()) < omega);
    if (selected.size() == before) {  // the successor was taken: the string is start alone
      taken_[start] = 1;
      selected.push_back(start);
    }
  }
  return 0;
}

int CentredConcentricRuin::select(const SolutionView& view, int omega, Random& random, std::vector<int>& selected) {
  const int centre = 1 + random.below(view.numCustomers);
  const int* ring = view.neighbours->of(centre);
  const int k = view.neighbours->k();
  for (int i = 0; i < k && static_cast<int>(selected.size()) < omega; ++i) selected.push_back(ring[i]);
  return 0;
}

int JumpingSequentialRuin::select(const SolutionView& view, int omega, Random& random, std::vector<int>& selected) {
  taken_.assign(view.numCustomers + 1, 0);
  omega = std::min(omega, view.numCustomers);
  while (static_cast<int>(selected.size()) < omega) {
    int start = 1 + random.below(view.numCustomers);
    while (taken_[start]) start = 1 + random.below(view.numCustomers);
    // Walk forward from start, wrapping over the depot and over taken
    // customers; reaching start again takes start itself.
    const int route = view.routeOf[start];
    int node = start;
    do {
      node = view.succ[node];
      if (node == 0) node = view.routeFirst[route];
      if (taken_[node]) continue;
      taken_[node] = 1;
      selected.push_back(node);
    } while (node != start && static_cast<int>(selected.size()) < omega);
  }
  return 0;
}

const char* builtinRuinNames() { return "concentric, sequential, concentric-ails2, sequential-ails2"; }

std::unique_ptr<RuinHeuristic> makeBuiltinRuin(const std::string& name) {
  if (name == "concentric") return std::make_unique<ConcentricRuin>();
  if (name == "sequential") return std::make_unique<SequentialRuin>();
  if (name == "concentric-ails2") return std::make_unique<CentredConcentricRuin>();
  if (name == "sequential-ails2") return std::make_unique<JumpingSequentialRuin>();
  return nullptr;
}

}  // namespace ails::solver

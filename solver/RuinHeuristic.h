#pragma once
// The ruin-heuristic interface: (solution view, omega, random stream) in,
// customers to remove out. The built-ins and the DSL (interpreted or
// JIT-compiled) implement it; RuinHost validates what comes back.

#include "solver/Instance.h"
#include "solver/NeighbourLists.h"
#include "solver/Random.h"
#include "solver/SelectionBuffer.h"

#include <string>
#include <vector>

namespace ails::solver {

// Read-only flat arrays of the current solution (all customers are routed
// when a ruin heuristic runs). pred/succ 0 is the depot; indices are nodes
// 1..numCustomers or routes 0..numRoutes-1.
struct SolutionView {
  const Instance* instance;
  const NeighbourLists* neighbours;
  const int* pred;
  const int* succ;
  const int* routeOf;
  const int* routeLoad;
  const int* routeSize;
  const int* routeFirst;
  int numRoutes;
  int numCustomers;
  const int* position;  // 0-based place of each routed customer in its route
};

class RuinHeuristic {
 public:
  virtual ~RuinHeuristic() = default;
  virtual std::string name() const = 0;
  // Writes up to omega distinct customers into `selected`, which arrives
  // empty with room for the view's numCustomers (the caller reserves it once).
  // Returns 0, or a non-zero fault status when the heuristic failed part way
  // (what it selected before the fault stands).
  virtual int select(const SolutionView& view, int omega, Random& random, SelectionBuffer& selected) = 0;
  // What the last fault was and where, for reports; empty when there was none.
  virtual std::string lastFault() const { return {}; }
};

}  // namespace ails::solver

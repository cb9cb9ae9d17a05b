#pragma once
// For every node, its k nearest customers in increasing distance (ties by id),
// excluding itself and the depot: the granular neighbourhoods of the local
// search, the insertion candidates of recreate and the rings of concentric ruin.

#include "solver/Instance.h"

#include <vector>

namespace ails::solver {

class NeighbourLists {
 public:
  NeighbourLists(const Instance& instance, int k);

  int k() const { return k_; }
  const int* of(int node) const { return flat_.data() + static_cast<std::size_t>(node) * k_; }

 private:
  int k_;
  std::vector<int> flat_;
};

}  // namespace ails::solver

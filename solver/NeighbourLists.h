#pragma once
// For every node, its k nearest customers in increasing distance (ties by id),
// excluding itself and the depot: the granular neighbourhoods of the local
// search, the insertion candidates of recreate and the rings of concentric ruin.

#include "solver/Instance.h"

#include <algorithm>
#include <vector>

namespace ails::solver {

// How the lists are found; both ways give the same lists.
enum class NeighbourSearch {
  Automatic,  // the k-d tree for coordinate rules from kKdTreeFromNodes nodes, else the scan
  Scan,       // every pair: O(n^2) distances, the only way for an EXPLICIT matrix
  KdTree,     // CustomerKdTree: about O(n (k + log n)); needs coordinates and a coordinate rule
};

class NeighbourLists {
 public:
  NeighbourLists(const Instance& instance, int k, NeighbourSearch search = NeighbourSearch::Automatic);

  int k() const { return k_; }
  // The length of the lists `NeighbourLists(instance, k)` keeps: k, capped at the other customers.
  static int lengthFor(const Instance& instance, int k) {
    return std::max(0, std::min(k, instance.numCustomers() - 1));
  }
  const int* of(int node) const { return flat_.data() + static_cast<std::size_t>(node) * k_; }

  // Where the tree starts to pay (k = 100, measured: 200 nodes 6 ms against the scan's 2 ms, 1,000 nodes 16
  // against 33 ms, 30,001 nodes 0.36 s against 5.6 s).
  static constexpr int kKdTreeFromNodes = 1000;

 private:
  void scan(const Instance& instance);
  void searchKdTree(const Instance& instance);

  int k_;
  std::vector<int> flat_;
};

// Per node: whether the depot is at most as far as its varphi-th nearest
// customer (varphi capped at the lists' length), i.e. whether AILS-II's lists
// (which hold the depot) would list it.
std::vector<char> depotAmongNearest(const Instance& instance, const NeighbourLists& neighbours, int varphi);

}  // namespace ails::solver

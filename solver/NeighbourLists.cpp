#include "solver/NeighbourLists.h"

#include <algorithm>
#include <queue>
#include <utility>

namespace ails::solver {

NeighbourLists::NeighbourLists(const Instance& instance, int k)
    : k_(std::max(0, std::min(k, instance.numCustomers() - 1))) {
  const int n = instance.numNodes();
  flat_.resize(static_cast<std::size_t>(n) * k_);
  if (k_ == 0) return;
  // A bounded max-heap per node keeps the scan at O(n^2) comparisons and O(k) memory.
  using Entry = std::pair<double, int>;
  std::vector<Entry> heap;
  heap.reserve(k_ + 1);
  for (int i = 0; i < n; ++i) {
    heap.clear();
    for (int j = 1; j < n; ++j) {
      if (j == i) continue;
      Entry e{instance.dist(i, j), j};
      if (static_cast<int>(heap.size()) < k_) {
        heap.push_back(e);
        std::push_heap(heap.begin(), heap.end());
      } else if (e < heap.front()) {
        std::pop_heap(heap.begin(), heap.end());
        heap.back() = e;
        std::push_heap(heap.begin(), heap.end());
      }
    }
    std::sort_heap(heap.begin(), heap.end());
    for (int m = 0; m < k_; ++m) flat_[static_cast<std::size_t>(i) * k_ + m] = heap[m].second;
  }
}

}  // namespace ails::solver

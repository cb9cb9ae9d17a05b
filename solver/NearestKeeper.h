#pragma once
// The k smallest (distance, id) pairs offered so far, as a bounded max-heap:
// O(k) memory and the one order (distance, then id) that the scan and the
// k-d tree of NeighbourLists share, so that both give the same lists.

#include <algorithm>
#include <utility>
#include <vector>

namespace ails::solver {

class NearestKeeper {
 public:
  using Entry = std::pair<double, int>;  // (distance, id): pairs compare by distance, then id

  explicit NearestKeeper(int k) : k_(k) { heap_.reserve(k + 1); }

  void clear() { heap_.clear(); }
  bool full() const { return static_cast<int>(heap_.size()) == k_; }
  // The largest pair kept; only when full().
  const Entry& worst() const { return heap_.front(); }

  void offer(double distance, int id) {
    const Entry e{distance, id};
    if (!full()) {
      heap_.push_back(e);
      std::push_heap(heap_.begin(), heap_.end());
    } else if (e < heap_.front()) {
      std::pop_heap(heap_.begin(), heap_.end());
      heap_.back() = e;
      std::push_heap(heap_.begin(), heap_.end());
    }
  }

  // Writes the ids, nearest first, into out[0..size) and empties the keeper.
  void takeSortedIds(int* out) {
    std::sort_heap(heap_.begin(), heap_.end());
    for (std::size_t m = 0; m < heap_.size(); ++m) out[m] = heap_[m].second;
    heap_.clear();
  }

 private:
  int k_;
  std::vector<Entry> heap_;
};

}  // namespace ails::solver

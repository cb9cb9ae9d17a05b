#pragma once
// The solver-owned buffer a ruin heuristic writes its selection into: storage
// sized once (to the instance's customers, kept between calls) and a count, so
// that a heuristic compiled to native code writes straight into it and no call
// copies or grows anything.

#include <cstddef>
#include <vector>

namespace ails::solver {

class SelectionBuffer {
 public:
  // Room for `capacity` customers without growing; keeps what was selected.
  void reserve(int capacity) {
    if (static_cast<int>(storage_.size()) < capacity) [[unlikely]]
      grow(capacity);
  }
  int capacity() const { return static_cast<int>(storage_.size()); }

  void clear() { count_ = 0; }
  void push_back(int customer) {
    if (count_ == capacity()) [[unlikely]]
      grow(2 * capacity() + 16);
    storage_[static_cast<std::size_t>(count_++)] = customer;
  }
  // For writers that fill data() directly (at most capacity() entries): the count they wrote.
  void setSize(int count) { count_ = count; }
  // Keeps the first `count` entries (count <= size()).
  void truncate(int count) { count_ = count < count_ ? count : count_; }

  int* data() { return storage_.data(); }
  const int* data() const { return storage_.data(); }
  std::size_t size() const { return static_cast<std::size_t>(count_); }
  bool empty() const { return count_ == 0; }
  int operator[](std::size_t i) const { return storage_[i]; }
  const int* begin() const { return storage_.data(); }
  const int* end() const { return storage_.data() + count_; }
  std::vector<int> toVector() const { return {begin(), end()}; }

 private:
  [[gnu::noinline]] void grow(int capacity) { storage_.resize(static_cast<std::size_t>(capacity)); }

  std::vector<int> storage_;
  int count_ = 0;
};

}  // namespace ails::solver

#include "solver/CustomerKdTree.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ails::solver {
namespace {

// Few enough that a leaf's scan is cheap, enough that the tree stays small.
constexpr int kLeafSize = 8;

// Shrinks a length bound by far more than the rounding error of the distance
// computation, so that the bound never exceeds a computed distance in its box.
constexpr double kBoundSlack = 1.0 - 1e-9;

}  // namespace

CustomerKdTree::CustomerKdTree(const Instance& instance) : instance_(&instance), ids_(instance.numCustomers()) {
  std::iota(ids_.begin(), ids_.end(), 1);
  cells_.reserve(4 * ids_.size() / kLeafSize + 1);
  if (!ids_.empty()) build(0, static_cast<int>(ids_.size()));
}

int CustomerKdTree::build(int begin, int end) {
  const Instance& inst = *instance_;
  Cell cell{inst.x(ids_[begin]), inst.y(ids_[begin]), inst.x(ids_[begin]), inst.y(ids_[begin]), begin, end,
            ids_[begin]};
  for (int p = begin; p < end; ++p) {
    const int id = ids_[p];
    cell.minX = std::min(cell.minX, inst.x(id)), cell.maxX = std::max(cell.maxX, inst.x(id));
    cell.minY = std::min(cell.minY, inst.y(id)), cell.maxY = std::max(cell.maxY, inst.y(id));
    cell.minId = std::min(cell.minId, id);
  }
  const int index = static_cast<int>(cells_.size());
  cells_.push_back(cell);
  if (end - begin <= kLeafSize) return index;

  // Median split across the wider side: depth log2(n / kLeafSize) even for duplicated points.
  const bool alongX = cell.maxX - cell.minX >= cell.maxY - cell.minY;
  const int middle = begin + (end - begin) / 2;
  std::nth_element(ids_.begin() + begin, ids_.begin() + middle, ids_.begin() + end,
                   [&](int a, int b) { return alongX ? inst.x(a) < inst.x(b) : inst.y(a) < inst.y(b); });
  const int left = build(begin, middle);
  const int right = build(middle, end);
  cells_[index].left = left;
  cells_[index].right = right;
  return index;
}

double CustomerKdTree::distanceBound(const Cell& cell, double x, double y) const {
  const double dx = std::max({0.0, cell.minX - x, x - cell.maxX});
  const double dy = std::max({0.0, cell.minY - y, y - cell.maxY});
  return instance_->distanceOfLength(std::sqrt(dx * dx + dy * dy) * kBoundSlack);
}

void CustomerKdTree::collectNearest(int node, NearestKeeper& keeper) const {
  if (cells_.empty()) return;
  search(0, 0.0, node, instance_->x(node), instance_->y(node), keeper);
}

void CustomerKdTree::search(int index, double cellBound, int node, double x, double y, NearestKeeper& keeper) const {
  const Cell& cell = cells_[index];
  if (keeper.full()) {
    const auto& [worstDistance, worstId] = keeper.worst();
    if (cellBound > worstDistance || (cellBound == worstDistance && cell.minId > worstId)) return;
  }
  if (cell.left < 0) {
    for (int p = cell.begin; p < cell.end; ++p)
      if (ids_[p] != node) keeper.offer(instance_->dist(node, ids_[p]), ids_[p]);
    return;
  }
  // The nearer child first, so that the keeper's k-th key is tight when the other one is tested.
  int near = cell.left, far = cell.right;
  double nearBound = distanceBound(cells_[near], x, y), farBound = distanceBound(cells_[far], x, y);
  if (farBound < nearBound) std::swap(near, far), std::swap(nearBound, farBound);
  search(near, nearBound, node, x, y, keeper);
  search(far, farBound, node, x, y, keeper);
}

}  // namespace ails::solver

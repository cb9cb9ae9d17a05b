#pragma once
// A 2-d tree over the customers' coordinates that finds a node's k nearest
// customers exactly as the scan of NeighbourLists ranks them: by
// Instance::dist (rounded, ceil or real, as the file says), ties by id.
//
// Our own tree rather than nanoflann's: nanoflann ranks by its own metric, so
// a rounded rule would need a k-nearest pass on real lengths and then a radius
// pass wide enough to catch every tie, whose size has no O(k) bound on grids
// and duplicated points. This query ranks by the exact key (Instance::dist,
// id) and skips a box only when the rule applied to a lower bound on its
// length (the rule is non-decreasing) cannot beat the k-th key kept, so its
// lists are the scan's by construction and its memory per query is O(k).

#include "solver/Instance.h"
#include "solver/NearestKeeper.h"

#include <vector>

namespace ails::solver {

class CustomerKdTree {
 public:
  // The instance needs coordinates and a coordinate rule; it must outlive the tree.
  explicit CustomerKdTree(const Instance& instance);

  // Offers `keeper` the customers other than `node` that can be among its nearest.
  void collectNearest(int node, NearestKeeper& keeper) const;

 private:
  struct Cell {
    double minX, minY, maxX, maxY;  // bounding box of its customers
    int begin, end;                 // its customers: ids_[begin, end)
    int minId;                      // smallest id among them: on a tied distance a box of larger ids loses
    int left = -1, right = -1;      // children, -1 for a leaf
  };

  int build(int begin, int end);
  double distanceBound(const Cell& cell, double x, double y) const;
  void search(int cell, double cellBound, int node, double x, double y, NearestKeeper& keeper) const;

  const Instance* instance_;
  std::vector<int> ids_;  // the customers, grouped by cell
  std::vector<Cell> cells_;
};

}  // namespace ails::solver

#pragma once
// A CVRP instance: node 0 is the depot, nodes 1..n are the customers.
// Distances come from a dense matrix for small or EXPLICIT instances and are
// computed from coordinates otherwise, so that 30,000 customers fit in memory.

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace ails::solver {

enum class DistanceRule { EuclideanRounded, EuclideanReal, EuclideanCeil, Explicit };

class Instance {
 public:
  // Coordinates may be empty (EXPLICIT without DISPLAY_DATA); `dense` may be
  // empty for coordinate rules, in which case distances are computed on demand.
  Instance(std::string name, int capacity, std::vector<int> demand, Eigen::Matrix<double, Eigen::Dynamic, 2> coords,
           DistanceRule rule, std::vector<double> dense, std::vector<int> fileIds);

  const std::string& name() const { return name_; }
  int numNodes() const { return static_cast<int>(demand_.size()); }
  int numCustomers() const { return numNodes() - 1; }
  int capacity() const { return capacity_; }
  int demand(int node) const { return demand_[node]; }
  const std::vector<int>& demands() const { return demand_; }
  // Minimum number of routes, ceil(sum q / Q).
  int minRoutes() const;
  bool hasCoordinates() const { return coords_.rows() == numNodes(); }
  double x(int node) const { return coords_(node, 0); }
  double y(int node) const { return coords_(node, 1); }
  DistanceRule rule() const { return rule_; }
  // The node's id in the input file (the depot need not be node 1 there).
  int fileId(int node) const { return fileIds_[node]; }

  double dist(int i, int j) const {
    if (!dense_.empty()) return dense_[static_cast<std::size_t>(i) * numNodes() + j];
    return computedDistance(i, j);
  }

  // The row-major numNodes^2 matrix, or null when distances are computed.
  const double* denseDistances() const { return dense_.empty() ? nullptr : dense_.data(); }
  // The coordinate columns, or null without coordinates.
  const double* xs() const { return hasCoordinates() ? coords_.data() : nullptr; }
  const double* ys() const { return hasCoordinates() ? coords_.data() + coords_.rows() : nullptr; }

  // A coordinate rule applied to a Euclidean length. It is non-decreasing, so
  // it turns a lower bound on a length into one on the distance (the k-d tree prunes with it).
  double distanceOfLength(double euclidean) const {
    switch (rule_) {
      case DistanceRule::EuclideanRounded: return std::floor(euclidean + 0.5);
      case DistanceRule::EuclideanCeil: return std::ceil(euclidean);
      default: return euclidean;
    }
  }

  // Dense storage is used up to this many nodes for coordinate rules (134 MB).
  static constexpr int kMaxDenseNodes = 4096;

 private:
  double computedDistance(int i, int j) const {
    const double dx = coords_(i, 0) - coords_(j, 0);
    const double dy = coords_(i, 1) - coords_(j, 1);
    return distanceOfLength(std::sqrt(dx * dx + dy * dy));
  }

  std::string name_;
  int capacity_;
  std::vector<int> demand_;
  long long totalDemand_ = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 2> coords_;
  DistanceRule rule_;
  std::vector<double> dense_;
  std::vector<int> fileIds_;
};

}  // namespace ails::solver

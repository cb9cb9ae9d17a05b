#include "solver/Instance.h"

#include <numeric>

namespace ails::solver {

Instance::Instance(std::string name, int capacity, std::vector<int> demand,
                   Eigen::Matrix<double, Eigen::Dynamic, 2> coords, DistanceRule rule, std::vector<double> dense,
                   std::vector<int> fileIds)
    : name_(std::move(name)),
      capacity_(capacity),
      demand_(std::move(demand)),
      coords_(std::move(coords)),
      rule_(rule),
      dense_(std::move(dense)),
      fileIds_(std::move(fileIds)) {
  totalDemand_ = std::accumulate(demand_.begin(), demand_.end(), 0LL);
  if (dense_.empty() && rule_ != DistanceRule::Explicit && numNodes() <= kMaxDenseNodes) {
    const int n = numNodes();
    dense_.resize(static_cast<std::size_t>(n) * n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) dense_[static_cast<std::size_t>(i) * n + j] = computedDistance(i, j);
  }
}

int Instance::minRoutes() const { return static_cast<int>((totalDemand_ + capacity_ - 1) / capacity_); }

}  // namespace ails::solver

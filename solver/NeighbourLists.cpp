#include "solver/NeighbourLists.h"

#include "solver/CustomerKdTree.h"
#include "solver/NearestKeeper.h"

#include <algorithm>
#include <stdexcept>

namespace ails::solver {

NeighbourLists::NeighbourLists(const Instance& instance, int k, NeighbourSearch search) : k_(lengthFor(instance, k)) {
  const bool treeFits = instance.hasCoordinates() && instance.rule() != DistanceRule::Explicit;
  if (search == NeighbourSearch::KdTree && !treeFits)
    throw std::invalid_argument("the k-d tree needs coordinates and a coordinate distance rule");
  if (search == NeighbourSearch::Automatic)
    search = treeFits && instance.numNodes() >= kKdTreeFromNodes ? NeighbourSearch::KdTree : NeighbourSearch::Scan;

  flat_.resize(static_cast<std::size_t>(instance.numNodes()) * k_);
  if (k_ == 0) return;
  if (search == NeighbourSearch::KdTree)
    searchKdTree(instance);
  else
    scan(instance);
}

void NeighbourLists::scan(const Instance& instance) {
  NearestKeeper keeper(k_);
  for (int i = 0; i < instance.numNodes(); ++i) {
    for (int j = 1; j < instance.numNodes(); ++j)
      if (j != i) keeper.offer(instance.dist(i, j), j);
    keeper.takeSortedIds(flat_.data() + static_cast<std::size_t>(i) * k_);
  }
}

void NeighbourLists::searchKdTree(const Instance& instance) {
  const CustomerKdTree tree(instance);
  NearestKeeper keeper(k_);
  for (int i = 0; i < instance.numNodes(); ++i) {
    tree.collectNearest(i, keeper);
    keeper.takeSortedIds(flat_.data() + static_cast<std::size_t>(i) * k_);
  }
}

std::vector<char> depotAmongNearest(const Instance& instance, const NeighbourLists& neighbours, int varphi) {
  varphi = std::min(varphi, neighbours.k());  // small instances have shorter lists
  std::vector<char> near(instance.numNodes(), 0);
  for (int u = 1; u < instance.numNodes(); ++u)
    near[u] = varphi == 0 || instance.dist(0, u) <= instance.dist(u, neighbours.of(u)[varphi - 1]);
  return near;
}

}  // namespace ails::solver

#include "solver/NeighbourLists.h"

#include "solver/Random.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace ails::test {
namespace {

using namespace solver;

const DistanceRule kCoordinateRules[] = {DistanceRule::EuclideanRounded, DistanceRule::EuclideanCeil,
                                         DistanceRule::EuclideanReal};

std::string ruleName(DistanceRule rule) {
  switch (rule) {
    case DistanceRule::EuclideanRounded: return "rounded";
    case DistanceRule::EuclideanCeil: return "ceil";
    case DistanceRule::EuclideanReal: return "real";
    default: return "explicit";
  }
}

// An instance of `nodes` nodes (depot first) at the coordinates `place` gives, unit demands.
Instance placedInstance(int nodes, DistanceRule rule, const std::function<std::pair<double, double>(int)>& place) {
  Eigen::Matrix<double, Eigen::Dynamic, 2> coords(nodes, 2);
  std::vector<int> demand(nodes, 1), fileIds(nodes);
  demand[0] = 0;
  for (int i = 0; i < nodes; ++i) {
    const auto [x, y] = place(i);
    coords(i, 0) = x, coords(i, 1) = y;
    fileIds[i] = i + 1;
  }
  return Instance("placed", nodes, std::move(demand), std::move(coords), rule, {}, std::move(fileIds));
}

void expectSameLists(const Instance& instance, const NeighbourLists& expected, const NeighbourLists& found,
                     const std::string& what) {
  ASSERT_EQ(expected.k(), found.k()) << what;
  for (int node = 0; node < instance.numNodes(); ++node)
    for (int m = 0; m < expected.k(); ++m)
      ASSERT_EQ(expected.of(node)[m], found.of(node)[m]) << what << ": node " << node << ", neighbour " << m;
}

void expectTreeMatchesScan(const Instance& instance, int k, const std::string& what) {
  expectSameLists(instance, NeighbourLists(instance, k, NeighbourSearch::Scan),
                  NeighbourLists(instance, k, NeighbourSearch::KdTree), what);
}

TEST(NeighbourLists, ScanIsSortedByDistanceThenIdAndSkipsTheDepotAndTheNodeItself) {
  const Instance& x = x101();
  const NeighbourLists lists(x, 30, NeighbourSearch::Scan);
  for (int node = 0; node < x.numNodes(); ++node)
    for (int m = 0; m < lists.k(); ++m) {
      const int v = lists.of(node)[m];
      EXPECT_NE(v, 0);
      EXPECT_NE(v, node);
      if (m > 0) {
        const int u = lists.of(node)[m - 1];
        EXPECT_TRUE(x.dist(node, u) < x.dist(node, v) || (x.dist(node, u) == x.dist(node, v) && u < v));
      }
    }
}

TEST(NeighbourLists, KdTreeMatchesTheScanOnRandomPoints) {
  for (DistanceRule rule : kCoordinateRules)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Random random(seed);
      const Instance instance = placedInstance(600, rule, [&](int) {
        return std::pair{random.below(100000) / 100.0, random.below(100000) / 100.0};
      });
      for (int k : {1, 7, 40, 100, 598})
        expectTreeMatchesScan(instance, k,
                              ruleName(rule) + " seed " + std::to_string(seed) + " k " + std::to_string(k));
    }
}

// Many nodes on few points, the depot among them: every distance ties many times.
TEST(NeighbourLists, KdTreeMatchesTheScanOnDuplicatedPoints) {
  for (DistanceRule rule : kCoordinateRules) {
    Random random(7);
    const Instance instance = placedInstance(500, rule, [&](int) {
      return std::pair{1.0 * random.below(4), 0.5 * random.below(3)};
    });
    for (int k : {1, 10, 100, 200})
      expectTreeMatchesScan(instance, k, "duplicates, " + ruleName(rule) + ", k " + std::to_string(k));
  }
}

// Grids whose spacing makes the rounded and ceil distances tie across rings (0.4: 0, 1 and 2 cover many
// lengths) and whose exact spacing makes equal real lengths (1.0).
TEST(NeighbourLists, KdTreeMatchesTheScanOnGrids) {
  for (DistanceRule rule : kCoordinateRules)
    for (double spacing : {0.4, 1.0, 3.0}) {
      const Instance instance = placedInstance(900, rule, [&](int i) {
        return std::pair{spacing * (i % 30), spacing * (i / 30)};
      });
      for (int k : {4, 8, 50, 100})
        expectTreeMatchesScan(instance, k,
                              "grid " + std::to_string(spacing) + ", " + ruleName(rule) + ", k " + std::to_string(k));
    }
}

// Above Instance::kMaxDenseNodes distances are computed, not read from the matrix.
TEST(NeighbourLists, KdTreeMatchesTheScanWithComputedDistances) {
  Random random(11);
  const Instance instance = placedInstance(Instance::kMaxDenseNodes + 500, DistanceRule::EuclideanRounded, [&](int) {
    return std::pair{1.0 * random.below(300), 1.0 * random.below(300)};
  });
  ASSERT_EQ(instance.denseDistances(), nullptr);
  const NeighbourLists scan(instance, 100, NeighbourSearch::Scan);
  expectSameLists(instance, scan, NeighbourLists(instance, 100, NeighbourSearch::KdTree), "computed distances");
  expectSameLists(instance, scan, NeighbourLists(instance, 100), "automatic choice");
}

TEST(NeighbourLists, KdTreeMatchesTheScanOnXInstances) {
  expectTreeMatchesScan(x101(), 100, "X-n101-k25");
  expectTreeMatchesScan(readInstance("X-n148-k46.vrp"), 100, "X-n148-k46");
}

TEST(NeighbourLists, AnExplicitMatrixIsScanned) {
  // Display coordinates do not make the matrix's distances Euclidean.
  Eigen::Matrix<double, Eigen::Dynamic, 2> coords(3, 2);
  coords << 0, 0, 1, 0, 2, 0;
  Instance instance("explicit", 10, {0, 1, 1}, coords, DistanceRule::Explicit, {0, 5, 1, 5, 0, 9, 1, 9, 0}, {1, 2, 3});
  EXPECT_THROW(NeighbourLists(instance, 1, NeighbourSearch::KdTree), std::invalid_argument);
  const NeighbourLists lists(instance, 1);
  EXPECT_EQ(lists.of(0)[0], 2);  // the matrix's nearest, not the geometric one
}

}  // namespace
}  // namespace ails::test

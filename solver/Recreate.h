#pragma once
// Recreate of AILS-II: removed customers, in random order, go back at the
// cheapest position next to their nearest routed neighbours, ignoring capacity
// (the feasibility phase repairs it). Distance-based insertion looks at the
// nearest routed neighbour only; cost-based at the varphi nearest.
//
// RecreateRule::Sisr inserts as SISR's recreate (Christiaens and Vanden Berghe
// 2020) does, within the same granular positions: the customers sorted at
// random, by demand (largest first), far from the depot first or close first
// (weights 4, 4, 2, 1); each position skipped with probability 0.01 (a
// "blink"); the cheapest position with room preferred to a cheaper one without.

#include "solver/AilsParams.h"
#include "solver/NeighbourLists.h"
#include "solver/Random.h"
#include "solver/WorkingSolution.h"

#include <limits>
#include <vector>

namespace ails::solver {

enum class InsertionRule { Distance, Cost };

struct InsertionChoice {
  double cost = std::numeric_limits<double>::infinity();
  int route = -1, position = 0;
};

// Keeps in `best` the cheaper of inserting u right after or right before the
// routed customer v (before the first customer means after the depot).
void offerInsertionsAround(const WorkingSolution& solution, int u, int v, InsertionChoice& best);

class Recreate {
 public:
  Recreate(const NeighbourLists& neighbours, int varphi, RecreateRule rule = RecreateRule::Ails2);
  // Orders `customers` (shuffled, or SISR's sort) and inserts them all.
  void insertAll(WorkingSolution& solution, std::vector<int>& customers, InsertionRule rule, Random& random);

 private:
  void insertOne(WorkingSolution& solution, int u, int limit);
  void insertOneSisr(WorkingSolution& solution, int u, Random& random);
  void sortSisr(const Instance& instance, std::vector<int>& customers, Random& random);
  const NeighbourLists* neighbours_;
  int varphi_;
  RecreateRule rule_;
};

// Fisher-Yates with our platform-independent stream.
void shuffle(std::vector<int>& items, Random& random);

}  // namespace ails::solver

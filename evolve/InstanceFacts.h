#pragma once
// What the prompt tells the LLM about the instances a heuristic is trained on:
// each one's size, the length of its neighbour lists and its fewest possible
// routes, as the evaluator runs them, and the range omega takes.

#include "evolve/Evaluator.h"

#include <string>
#include <vector>

namespace ails::evolve {

struct InstanceFacts {
  std::string name;
  int customers = 0;
  int neighbours = 0;  // num_neighbours(), as the evaluator's neighbour lists have it
  int fewestRoutes = 0;
};

InstanceFacts factsOf(const solver::Instance& instance);
std::vector<InstanceFacts> factsOf(const std::vector<TrainingInstance>& instances);  // reads each file

// The prompt's section on the instances; empty for no instances.
std::string describeInstances(const std::vector<InstanceFacts>& facts);

}  // namespace ails::evolve

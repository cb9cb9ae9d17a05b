#include "evolve/InstanceFacts.h"

#include "solver/CvrplibReader.h"
#include "solver/NeighbourLists.h"

#include <algorithm>
#include <numeric>

namespace ails::evolve {

InstanceFacts factsOf(const solver::Instance& instance) {
  const solver::AilsParams params;
  const long long demand = std::accumulate(instance.demands().begin(), instance.demands().end(), 0LL);
  InstanceFacts f;
  f.name = instance.name();
  f.customers = instance.numCustomers();
  f.neighbours =
      solver::NeighbourLists::lengthFor(instance, std::max(params.knnSize, params.varphi));  // as TrainingSet
  f.fewestRoutes = static_cast<int>((demand + instance.capacity() - 1) / std::max(instance.capacity(), 1));
  return f;
}

std::vector<InstanceFacts> factsOf(const std::vector<TrainingInstance>& instances) {
  std::vector<InstanceFacts> facts;
  for (const auto& t : instances) {
    InstanceFacts f = factsOf(solver::readCvrplib(t.path));
    f.name = t.name;
    facts.push_back(f);
  }
  return facts;
}

std::string describeInstances(const std::vector<InstanceFacts>& facts) {
  if (facts.empty()) return {};
  const int initialOmega = static_cast<int>(solver::AilsParams{}.dMax);
  std::string out =
      "## The instances it is trained on\n\n"
      "| instance | customers n | num_neighbours() | routes, at least |\n|---|---:|---:|---:|\n";
  for (const auto& f : facts)
    out += "| " + f.name + " | " + std::to_string(f.customers) + " | " + std::to_string(f.neighbours) + " | " +
           std::to_string(f.fewestRoutes) + " |\n";
  out += "\nomega is at least 1 and at most n - 2. The solver starts it at " + std::to_string(initialOmega) +
         " (or n - 2 when smaller)\nand adapts it while it runs: larger when the ruins change the solution less "
         "than it wants,\nsmaller when they change it more. Do not assume omega is small next to a route or to "
         "num_neighbours().\n";
  return out;
}

}  // namespace ails::evolve

#include "app/BenchPlan.h"

#include "app/BestKnown.h"
#include "app/InstancePaths.h"
#include "app/Protocols.h"
#include "solver/Ails.h"
#include "solver/InputError.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace ails::app {
namespace fs = std::filesystem;

namespace {

// Only the header's DIMENSION is needed for planning; the full read happens in the run.
int customersInHeader(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("DIMENSION", 0) == 0) return std::atoi(line.substr(line.find(':') + 1).c_str()) - 1;
  return 0;
}

}  // namespace

double BenchPlan::budget(const PlannedInstance& instance) const {
  if (iterations) return static_cast<double>(*iterations);
  // The rule of `ails evolve`'s budgets, so that a comparison can repeat a validation's runs.
  if (iterationsPerCustomer)
    return static_cast<double>(solver::scaledIterations(*iterationsPerCustomer, instance.customers));
  return budgetSeconds(instance);
}

std::string BenchPlan::describeBudget() const {
  char text[80];
  if (iterations)
    std::snprintf(text, sizeof text, "%lld iterations", *iterations);
  else if (iterationsPerCustomer)
    std::snprintf(text, sizeof text, "%g x n iterations (n customers)", *iterationsPerCustomer);
  else
    std::snprintf(text, sizeof text, "%g x n s", factor);
  return text;
}

BenchPlan planBench(const BenchSelection& s) {
  const auto protocol = findProtocol(s.protocol);
  if (!protocol && s.instances.empty()) throw solver::InputError("--protocol " + s.protocol + ": unknown protocol");
  BenchPlan plan;
  plan.label = s.instances.empty() ? s.protocol : "custom";
  plan.instancesDir = s.instancesDir.empty() ? defaultInstancesDir() : s.instancesDir;
  plan.factor = s.factor.value_or(protocol ? protocol->timeFactor : 0.1);
  plan.seeds = s.seeds;
  if (s.iterations && s.iterationsPerCustomer)
    throw solver::InputError("--iterations and --iterations-per-customer exclude each other");
  plan.iterations = s.iterations;
  plan.iterationsPerCustomer = s.iterationsPerCustomer;
  if (plan.seeds.empty())
    for (int seed = 1; seed <= (protocol ? protocol->seeds : 1); ++seed) plan.seeds.push_back(seed);
  for (const auto& name : s.instances.empty() ? protocol->instances : s.instances) {
    PlannedInstance instance;
    instance.path = findInstance(plan.instancesDir, name);
    instance.name = fs::path(instance.path).stem().string();
    instance.customers = customersInHeader(instance.path);
    instance.n = protocolSize(instance.name, instance.customers);
    instance.bks = lookUpBestKnown(instance.path, instance.name);
    plan.instances.push_back(instance);
  }
  return plan;
}

}  // namespace ails::app

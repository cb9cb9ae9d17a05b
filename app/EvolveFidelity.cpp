#include "app/EvolveFidelity.h"

#include "evolve/EvolveConfig.h"
#include "evolve/Validation.h"
#include "solver/InputError.h"
#include "stats/Spearman.h"

#include <cstdio>
#include <map>
#include <sstream>
#include <tuple>

namespace ails::app {

namespace {

std::string describeBudget(const evolve::EvolveConfig& c) {
  char text[120];
  if (c.budget.iterationsPerCustomer > 0)
    std::snprintf(text, sizeof text, "%g x n iterations", c.budget.iterationsPerCustomer);
  else if (c.budget.iterations > 0)
    std::snprintf(text, sizeof text, "%lld iterations", c.budget.iterations);
  else
    std::snprintf(text, sizeof text, "%g s", c.budget.seconds);
  return text + std::string(", ") + std::to_string(c.instances.size()) + " instances x " +
         std::to_string(c.seeds.size()) + " seeds";
}

using Slot = std::tuple<int, int, std::string>;  // generation, slot, source

}  // namespace

std::string fidelityReport(const evolve::Archive& validated, const std::vector<std::string>& others) {
  const auto validation = evolve::storedValidation(validated);
  if (!validation) throw solver::InputError(validated.path() + ": no validation stored (run ails evolve validate)");
  std::map<long long, evolve::CandidateRecord> byId;
  for (auto& c : validated.candidates()) byId[c.id] = c;
  std::map<Slot, double> validatedGap;
  for (const auto& v : validation->candidates)
    if (!v.seed && v.blocks == validation->blocks) {
      const auto& c = byId.at(v.id);
      validatedGap[{c.generation, c.slot, c.source}] = v.meanGap;
    }
  if (validatedGap.size() < 3)
    throw solver::InputError(validated.path() + ": only " + std::to_string(validatedGap.size()) +
                             " candidates ran every validation block; validate with --alpha 0 and a larger --top");
  std::ostringstream out;
  out << "Training rank against validation rank (" << validatedGap.size() << " candidates the validation ran on all "
      << validation->blocks
      << " blocks):\n\n| archive | training budget | candidates | Spearman rho |\n|---|---|---:|---:|\n";
  std::vector<std::string> paths{validated.path()};
  paths.insert(paths.end(), others.begin(), others.end());
  for (const auto& path : paths) {
    const evolve::Archive archive = evolve::Archive::openReadOnly(path);
    std::vector<double> training, validation;
    for (const auto& c : archive.candidates()) {
      const auto it = validatedGap.find({c.generation, c.slot, c.source});
      if (it == validatedGap.end() || !c.fitness) continue;
      training.push_back(*c.fitness);
      validation.push_back(it->second);
    }
    char rho[32] = "-", line[400];
    if (training.size() >= 2) std::snprintf(rho, sizeof rho, "%.3f", stats::spearman(training, validation));
    std::snprintf(line, sizeof line, "| %s | %s | %zu | %s |\n", path.c_str(),
                  describeBudget(evolve::configFromJson(archive.config())).c_str(), training.size(), rho);
    out << line;
  }
  return out.str();
}

}  // namespace ails::app

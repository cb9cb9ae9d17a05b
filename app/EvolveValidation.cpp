#include "app/EvolveValidation.h"

#include "app/ArchivedInstances.h"
#include "app/InstancePaths.h"
#include "app/Protocols.h"
#include "evolve/EvolveConfig.h"
#include "solver/InputError.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <thread>

#include <unistd.h>

namespace ails::app {

evolve::ValidationSummary runValidation(evolve::Archive& archive, const ValidateArgs& a) {
  const evolve::EvolveConfig config = evolve::configFromJson(archive.config());
  std::vector<std::string> names = a.instances;
  if (names.empty()) {
    const auto protocol = findProtocol(a.protocol);
    if (!protocol) throw solver::InputError("validation: unknown protocol " + a.protocol);
    names = protocol->instances;
  }
  evolve::ValidationOptions o;
  o.instances = namedInstances(names, a.instancesDir.empty() ? defaultInstancesDir() : a.instancesDir);
  for (const auto& v : o.instances)
    for (const auto& t : config.instances)
      if (v.name == t.name)
        throw solver::InputError("validation: " + v.name + " is a training instance of this run; validate on others");
  o.seeds = a.seeds;
  o.iterationsPerCustomer = a.iterationsPerCustomer;
  o.top = a.top;
  o.alpha = a.alpha;
  o.firstTest = a.firstTest;
  o.backend = config.backend;
  o.fuel = config.budget.fuel;
  o.workers = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const bool show = !a.quiet;
  return evolve::validate(archive, o, [show](int block, int blocks, const std::vector<long long>& running) {
    if (!show) return;
    std::fprintf(stderr, "%svalidation: block %d of %d, %zu heuristics in the race%s", ::isatty(2) ? "\r\033[K" : "",
                 block + 1, blocks, running.size(), ::isatty(2) ? "" : "\n");
    std::fflush(stderr);
  });
}

std::string validationSection(const evolve::ValidationSummary& s) {
  std::ostringstream out;
  char line[400];
  out << "\n## Validation\n\n" << s.instances.size() << " instances the training did not see (";
  for (std::size_t i = 0; i < s.instances.size(); ++i) out << (i ? ", " : "") << s.instances[i];
  out << "), seeds";
  for (auto seed : s.seeds) out << ' ' << seed;
  std::snprintf(line, sizeof line,
                ", %.0f x n iterations per run; a race (Wilcoxon against the leader, alpha %.2f) over %d blocks, "
                "%.2f CPU-hours.\n\n",
                s.iterationsPerCustomer, s.alpha, s.blocks, s.cpuSeconds / 3600);
  out << line << "| rank | candidate | operator | training fitness % | validated mean gap % | blocks run | status |\n"
      << "|---:|---:|---|---:|---:|---:|---|\n";
  int rank = 0;
  for (const auto& c : s.candidates) {
    const std::string status = c.leftAfter ? "left after " + std::to_string(c.leftAfter) + " blocks"
                                           : (c.seed ? "seed (reference)" : (c.id == s.best ? "best" : "in the race"));
    char training[32] = "-";
    if (c.trainingFitness) std::snprintf(training, sizeof training, "%.4f", *c.trainingFitness);
    std::snprintf(line, sizeof line, "| %d | #%lld | %s | %s | %.4f | %d | %s |\n", ++rank, c.id, c.op.c_str(),
                  training, c.meanGap, c.blocks, status.c_str());
    out << line;
  }
  if (s.best != 0) {
    out << "\nThe best contender, #" << s.best << ", against each seed over the " << s.blocks
        << " blocks (difference in gap points, negative: the contender is better):\n\n"
        << "| seed | mean paired difference | 95 % interval | W/T/L | Wilcoxon p |\n|---:|---:|---|---|---:|\n";
    for (const auto& a : s.againstSeeds) {
      const auto& c = a.comparison;
      std::snprintf(line, sizeof line, "| #%lld | %+.4f | [%+.4f, %+.4f] | %d/%d/%d | %.3g |\n", a.seed,
                    c.meanDifference, c.interval.low, c.interval.high, c.wins, c.ties, c.losses, c.wilcoxon.pValue);
      out << line;
    }
    out << "\n"
        << (s.beatsEverySeed() ? "The best contender beats every seed with significance."
                               : "The best contender does not beat every seed with significance.")
        << "\n";
  }
  return out.str();
}

}  // namespace ails::app

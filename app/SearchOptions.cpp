#include "app/SearchOptions.h"

#include "app/OptionChecks.h"
#include "loader/HeuristicLoader.h"
#include "loader/RuinSpec.h"
#include "solver/AilsRules.h"
#include "solver/BuiltinRuins.h"
#include "solver/InputError.h"

namespace ails::app {

namespace {

std::string rulesHelp() {
  std::string text = "A rule of the search, repeatable, as NAME=VALUE (the first value is the default):";
  for (const auto& rule : solver::ruleDescriptions()) {
    text += "\n  " + rule.name + " = ";
    for (std::size_t i = 0; i < rule.values.size(); ++i) text += (i ? " | " : "") + rule.values[i];
    text += ": " + rule.meaning;
  }
  return text;
}

}  // namespace

void addSearchOptions(CLI::App& command, SearchOptions& o) {
  command
      .add_option("--ruin", o.ruins,
                  "Ruin heuristic, repeatable: a built-in (concentric, sequential; default: both; concentric-ails2 "
                  "and sequential-ails2 are AILS-II's exact variants) or a .rh file, with parameter settings as "
                  "FILE.rh:name=value,name=value")
      ->group("Search");
  command.add_option("--backend", o.backend, "How .rh heuristics run: auto (the JIT when built in), jit or interp")
      ->capture_default_str()
      ->group("Search");
  command.add_option("--fuel", o.fuel, "Loop iterations a .rh heuristic may run per call")
      ->capture_default_str()
      ->check(CLI::Range(1LL, 1LL << 50))
      ->group("Search");
  command.add_flag("--no-round", o.noRound, "Real-valued EUC_2D distances instead of CVRPLIB's rounding")
      ->group("Search");
  auto& p = o.params;
  command.add_option("--varphi", p.varphi, "Granular neighbourhood size")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000))
      ->group("AILS parameters");
  command.add_option("--knn", p.knnSize, "Stored neighbour-list length (concentric ruin range)")
      ->capture_default_str()
      ->check(CLI::Range(1, 5000))
      ->group("AILS parameters");
  command.add_option("--gamma", p.gamma, "Iterations between omega and eta updates")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000))
      ->group("AILS parameters");
  command.add_option("--dmin", p.dMin, "Final reference distance")
      ->capture_default_str()
      ->check(positiveNumber())
      ->group("AILS parameters");
  command.add_option("--dmax", p.dMax, "Initial reference distance and initial omega")
      ->capture_default_str()
      ->check(positiveNumber())
      ->group("AILS parameters");
  command.add_option("--eta-min", p.etaMin, "Final acceptance weight eta")
      ->capture_default_str()
      ->check(CLI::Range(1e-9, 1.0))
      ->group("AILS parameters");
  command.add_option("--eta-max", p.etaMax, "Initial acceptance weight eta")
      ->capture_default_str()
      ->check(CLI::Range(1e-9, 1.0))
      ->group("AILS parameters");
  command.add_option("--epsilon", p.epsilon, "Least improvement that counts as a new best")
      ->capture_default_str()
      ->check(nonNegativeNumber())
      ->group("AILS parameters");
  // Checked before it is applied, so that a bad value is a usage error, not an exception.
  const CLI::Validator knownRule(
      [](std::string& value) {
        solver::AilsParams scratch;
        try {
          solver::setRule(scratch, value);
        } catch (const solver::InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      },
      "NAME=VALUE");
  command.add_option("--rule", o.rules, rulesHelp())
      ->check(knownRule)
      ->each([&p](const std::string& value) { solver::setRule(p, value); })
      ->group("AILS parameters");
}

std::vector<std::unique_ptr<solver::RuinHeuristic>> makeRuins(const SearchOptions& options) {
  std::vector<std::unique_ptr<solver::RuinHeuristic>> ruins;
  const loader::Backend backend = loader::parseBackend(options.backend);
  for (const auto& name : options.ruins) {
    if (loader::isDslRuin(name)) {
      ruins.push_back(loader::loadDslRuin(name, backend, options.fuel));
      continue;
    }
    auto ruin = solver::makeBuiltinRuin(name);
    if (!ruin)
      throw solver::InputError("--ruin " + name + ": unknown ruin heuristic (built-ins: " + solver::builtinRuinNames() +
                               "; or a FILE.rh)");
    ruins.push_back(std::move(ruin));
  }
  if (ruins.empty()) throw solver::InputError("--ruin: at least one ruin heuristic is needed");
  return ruins;
}

std::vector<solver::RuinHeuristic*> borrow(const std::vector<std::unique_ptr<solver::RuinHeuristic>>& owned) {
  std::vector<solver::RuinHeuristic*> out;
  for (const auto& r : owned) out.push_back(r.get());
  return out;
}

}  // namespace ails::app

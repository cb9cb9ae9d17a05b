#include "evolve/Probe.h"

#include "evolve/ContentHash.h"
#include "loader/HeuristicLoader.h"
#include "loader/ParameterBinding.h"

#include <algorithm>
#include <cstdio>

namespace ails::evolve {

ProbeSet::ProbeSet(const solver::Instance& instance) {
  states_.push_back(std::make_unique<solver::StartingState>(instance, 1, true));
  states_.push_back(std::make_unique<solver::StartingState>(instance, 2, false));
}

ProbeResult ProbeSet::run(const std::shared_ptr<const dsl::CheckedProgram>& program, std::int64_t fuel,
                          loader::Backend backend) const {
  ProbeResult result;
  ContentHash hash;  // over every selection, in order
  std::vector<dsl::ParamValue> params = loader::bindParameters(program->program, {}, program->file.name());
  dsl::DslRuin ruin(program, loader::makeExecutable(program, backend), params, fuel, program->program.name);
  solver::SelectionBuffer selected;
  for (const auto& state : states_) {
    const solver::SolutionView view = state->view();
    for (int omega : {5, 15, 30, 60}) {
      for (std::uint64_t seed : {11u, 12u, 13u}) {
        solver::Random random(seed);
        selected.clear();
        const int status = ruin.select(view, omega, random, selected);
        const int wanted = std::min(omega, view.numCustomers);
        if (status != 0 && result.fault.empty()) result.fault = ruin.lastFault();
        if (static_cast<int>(selected.size()) < wanted && result.fault.empty())
          result.fault = "selected " + std::to_string(selected.size()) + " of " + std::to_string(wanted) +
                         " customers at omega " + std::to_string(omega);
        // The solver keeps the first omega (RuinHost): what lies beyond is not behaviour.
        if (static_cast<int>(selected.size()) > omega) selected.truncate(omega);
        hash.add(static_cast<std::uint64_t>(omega));
        for (int c : selected) hash.add(static_cast<std::uint64_t>(c));
      }
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash.value()));
  result.signature = hex;
  return result;
}

}  // namespace ails::evolve

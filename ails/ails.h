#pragma once
// The entry point of the library for a program that links ails::ails: read a CVRPLIB instance,
// make ruin heuristics as `ails solve --ruin` does (built-in names or .rh files), run AILS, check
// the result with the independent checker. A thin layer: the headers it includes stay the API.

#include "loader/Backend.h"
#include "loader/HeuristicLoader.h"
#include "loader/RuinSpec.h"
#include "solver/Ails.h"
#include "solver/BuiltinRuins.h"
#include "solver/CvrplibReader.h"
#include "solver/InputError.h"
#include "solver/SolutionChecker.h"
#include "solver/SolutionIo.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ails {

// A built-in name ("concentric", "sequential") or a .rh file with optional parameter settings
// ("heuristics/en.rh:step=10"), the .rh run by `backend` with `fuel` per call; throws
// solver::InputError for an unknown name or a file with errors (every diagnostic in what()).
inline std::unique_ptr<solver::RuinHeuristic> makeRuin(const std::string& spec,
                                                       loader::Backend backend = loader::defaultBackend(),
                                                       std::int64_t fuel = dsl::kDefaultFuel) {
  if (loader::isDslRuin(spec)) return loader::loadDslRuin(spec, backend, fuel);
  if (auto ruin = solver::makeBuiltinRuin(spec)) return ruin;
  throw solver::InputError(spec + ": unknown ruin heuristic (built-ins: " + solver::builtinRuinNames() +
                           "; or a FILE.rh)");
}

// AILS from `seed` until `stop`, over the neighbour lists `ails solve` builds, so that the same
// seed, iterations, parameters and heuristics give its solution. `ruins` are borrowed (at least one).
inline solver::SearchResult solve(const solver::Instance& instance, const std::vector<solver::RuinHeuristic*>& ruins,
                                  const solver::StopRule& stop, std::uint64_t seed,
                                  const solver::AilsParams& params = {}, solver::SearchObserver* observer = nullptr) {
  const solver::NeighbourLists neighbours(instance, std::max(params.knnSize, params.varphi));
  return solver::Ails(instance, neighbours, params, ruins, seed).run(stop, observer);
}

}  // namespace ails

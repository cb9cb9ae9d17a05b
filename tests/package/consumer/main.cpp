// consumer INSTANCE RUIN ITERATIONS SEED: solves INSTANCE with one ruin heuristic (a built-in name
// or a .rh file) for ITERATIONS iterations, checks the best solution and prints its cost.
#include <ails/ails.h>

#include <iostream>
#include <stdexcept>
#include <string>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: consumer INSTANCE RUIN ITERATIONS SEED\n";
    return 2;
  }
  ails::solver::StopRule stop;
  unsigned long long seed = 0;
  try {
    stop.iterations = std::stoll(argv[3]);
    seed = std::stoull(argv[4]);
  } catch (const std::logic_error&) {
    std::cerr << "error: ITERATIONS and SEED are numbers, not '" << argv[3] << "' and '" << argv[4] << "'\n";
    return 2;
  }
  try {
    const ails::solver::Instance instance = ails::solver::readCvrplib(argv[1]);
    const auto ruin = ails::makeRuin(argv[2]);
    const ails::solver::SearchResult result = ails::solve(instance, {ruin.get()}, stop, seed);
    const ails::solver::CheckReport check = ails::solver::checkSolution(instance, result.best, result.cost);
    if (!check.feasible) {
      std::cerr << "the checker rejects the solution:\n";
      for (const auto& violation : check.violations) std::cerr << "  " << violation << '\n';
      return 1;
    }
    std::cout << instance.name() << ": valid, " << check.routes << " routes, cost "
              << ails::solver::formatCost(check.cost) << ", " << result.iterations << " iterations, ruin "
              << ruin->name() << ", back end " << ails::loader::backendName(ails::loader::defaultBackend()) << '\n';
  } catch (const ails::solver::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  return 0;
}

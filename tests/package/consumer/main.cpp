// consumer INSTANCE RUIN ITERATIONS SEED: solves INSTANCE with one ruin heuristic (a built-in name
// or a .rh file) for ITERATIONS iterations, checks the best solution and prints its cost.
#include <ails/ails.h>

#include <charconv>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: consumer INSTANCE RUIN ITERATIONS SEED\n";
    return 2;
  }
  // Whole decimal numbers only: "300abc" and "-1" are errors, as in `ails`.
  const auto whole = [](const char* text, auto& value) {
    const char* end = text + std::strlen(text);
    const auto [stop, error] = std::from_chars(text, end, value);
    return error == std::errc() && stop == end;
  };
  long long iterations = 0;
  std::uint64_t seed = 0;
  if (!whole(argv[3], iterations) || iterations <= 0 || !whole(argv[4], seed)) {
    std::cerr << "error: ITERATIONS (> 0) and SEED are whole numbers, not '" << argv[3] << "' and '" << argv[4]
              << "'\n";
    return 2;
  }
  ails::solver::StopRule stop;
  stop.iterations = iterations;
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

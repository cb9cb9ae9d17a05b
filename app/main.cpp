// `ails`: the AILS-AHD CVRP solver's command line.

#include "app/BenchCommand.h"
#include "app/CheckSolutionCommand.h"
#include "app/SolveCommand.h"
#include "solver/InputError.h"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  using namespace ails::app;
  CLI::App app{"AILS-AHD: a CVRP solver (Adaptive Iterated Local Search) with pluggable ruin heuristics"};
  app.require_subcommand(1);
  SolveArgs solve;
  BenchArgs bench;
  CheckSolutionArgs check;
  CLI::App* solveCommand = addSolveCommand(app, solve);
  CLI::App* benchCommand = addBenchCommand(app, bench);
  CLI::App* checkCommand = addCheckSolutionCommand(app, check);
  CLI11_PARSE(app, argc, argv);
  try {
    if (solveCommand->parsed()) return runSolve(solve);
    if (benchCommand->parsed()) return runBench(bench);
    if (checkCommand->parsed()) return runCheckSolution(check);
  } catch (const ails::solver::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << '\n';
    return 3;
  }
  return 0;
}

// `ails`: the AILS-AHD CVRP solver's command line.

#include "app/BenchCommand.h"
#include "app/CheckSolutionCommand.h"
#include "app/ErrorReporting.h"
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
  return runReportingErrors([&] {
    if (solveCommand->parsed()) return runSolve(solve);
    if (benchCommand->parsed()) return runBench(bench);
    if (checkCommand->parsed()) return runCheckSolution(check);
    return 0;
  });
}

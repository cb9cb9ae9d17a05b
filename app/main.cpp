// `ails`: the AILS-AHD CVRP solver's command line.

#include "app/BenchCommand.h"
#include "app/CheckSolutionCommand.h"
#include "app/ErrorReporting.h"
#include "app/EvolveCommand.h"
#include "app/OptionChecks.h"
#include "app/SolutionJson.h"
#include "app/SolveCommand.h"
#include "app/Version.h"
#include "solver/InputError.h"

#include <CLI/CLI.hpp>
#ifdef AILS_HAVE_MPI
#include "evolve/mpi/EvaluatorRank.h"
#include "evolve/mpi/Session.h"
#endif

#include <iostream>

int main(int argc, char** argv) {
  using namespace ails::app;
#ifdef AILS_HAVE_MPI
  // Under mpirun or srun, ranks other than 0 evaluate for rank 0's `ails evolve`.
  const auto mpi = ails::evolve::mpi::Session::startIfLaunched(argc, argv);
  if (mpi && mpi->rank() > 0) return runReportingErrors([&] { return ails::evolve::mpi::runEvaluatorRank(*mpi); });
#endif
  CLI::App app{"AILS-AHD: a CVRP solver (Adaptive Iterated Local Search) with pluggable ruin heuristics"};
  app.require_subcommand(1);
  app.set_version_flag("--version", versionText("ails"));
  SolveArgs solve;
  BenchArgs bench;
  CheckSolutionArgs check;
  EvolveArgs evolve;
  CLI::App* solveCommand = addSolveCommand(app, solve);
  CLI::App* benchCommand = addBenchCommand(app, bench);
  CLI::App* checkCommand = addCheckSolutionCommand(app, check);
  const EvolveCommands evolveCommands = addEvolveCommands(app, evolve);
  checkNumericOptions(app);
  ErrorReport errors;
  errors.jsonCommand(solveCommand, kSolutionSchema);
  errors.jsonCommand(checkCommand, kCheckSchema);
  const int exitCode = runReportingErrors(errors, [&] {
    if (const auto end = parseCommandLine(app, argc, argv, errors)) return *end;
    if (solveCommand->parsed()) return runSolve(solve);
    if (benchCommand->parsed()) return runBench(bench);
    if (checkCommand->parsed()) return runCheckSolution(check);
    if (evolveCommands.report->parsed()) return runEvolveReport(evolve);
    if (evolveCommands.exportBest->parsed()) return runEvolveExport(evolve);
    if (evolveCommands.validate->parsed()) return runEvolveValidate(evolve);
    if (evolveCommands.fidelity->parsed()) return runEvolveFidelity(evolve);
    if (evolveCommands.run->parsed()) return runEvolve(evolve, *evolveCommands.run);
    return 0;
  });
#ifdef AILS_HAVE_MPI
  if (mpi) return mpi->end(exitCode);
#endif
  return exitCode;
}

#include "app/CheckSolutionCommand.h"

#include "solver/CvrplibReader.h"
#include "solver/SolutionChecker.h"
#include "solver/SolutionIo.h"

#include <iostream>

namespace ails::app {

CLI::App* addCheckSolutionCommand(CLI::App& app, CheckSolutionArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "check-solution",
      "Check a CVRPLIB .sol against its instance: every customer once, no route over capacity, the cost "
      "recomputed (and compared with its Cost line). Exit 0 if valid, 1 if not.");
  cmd->add_option("instance", a.instance, "CVRPLIB .vrp file")->required()->check(CLI::ExistingFile);
  cmd->add_option("solution", a.solution, "CVRPLIB .sol file")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--no-round", a.noRound, "Real-valued EUC_2D distances");
  return cmd;
}

int runCheckSolution(const CheckSolutionArgs& a) {
  const solver::Instance instance = solver::readCvrplib(a.instance, {!a.noRound});
  const solver::SolutionFile file = solver::readSolution(a.solution);
  const solver::CheckReport report = solver::checkSolution(instance, file.solution, file.cost);
  if (report.feasible) {
    std::cout << a.solution << ": valid, " << report.routes << " routes, cost " << solver::formatCost(report.cost)
              << '\n';
    return 0;
  }
  std::cout << a.solution << ": INVALID (recomputed cost " << solver::formatCost(report.cost) << ")\n";
  for (const auto& v : report.violations) std::cout << "  " << v << '\n';
  return 1;
}

}  // namespace ails::app

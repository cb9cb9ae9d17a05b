#include "app/CheckSolutionCommand.h"

#include "app/ErrorReporting.h"
#include "app/SolutionJson.h"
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
  cmd->add_flag("--json", a.json, "Print the verdict as JSON on stdout (docs/json-schema.md)");
  cmd->add_flag("--verbose,-v", a.verbose, "Name the keys of the .sol's lines that were ignored (Time, Vehicles, ...)");
  return cmd;
}

int runCheckSolution(const CheckSolutionArgs& a) {
  const solver::Instance instance = solver::readCvrplib(a.instance, {!a.noRound});
  const solver::SolutionFile file = solver::readSolution(a.solution);
  const solver::CheckReport report = solver::checkSolution(instance, file.solution, file.cost);
  if (a.verbose && !file.ignoredKeys.empty()) {
    std::cerr << a.solution << ": ignored the lines with the keys";
    for (std::size_t k = 0; k < file.ignoredKeys.size(); ++k) std::cerr << (k ? ", " : " ") << file.ignoredKeys[k];
    std::cerr << '\n';
  }
  if (a.json) {
    std::cout << jsonLine(checkDocument({instance, a.solution, report, file.cost, file.ignoredKeys})) << std::endl;
    return report.feasible ? 0 : kExitCheckFailed;
  }
  if (report.feasible) {
    std::cout << a.solution << ": valid, " << report.routes << " routes, cost " << solver::formatCost(report.cost)
              << '\n';
    return 0;
  }
  std::cout << a.solution << ": INVALID (recomputed cost " << solver::formatCost(report.cost) << ")\n";
  for (const auto& v : report.violations) std::cout << "  " << v << '\n';
  return kExitCheckFailed;
}

}  // namespace ails::app

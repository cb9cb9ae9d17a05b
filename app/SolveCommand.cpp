#include "app/SolveCommand.h"

#include "app/BestKnown.h"
#include "app/ErrorReporting.h"
#include "app/OptionChecks.h"
#include "app/ProgressLine.h"
#include "app/SolutionJson.h"
#include "app/Svg.h"
#include "solver/Ails.h"
#include "solver/CvrplibReader.h"
#include "solver/InputError.h"
#include "solver/SolutionChecker.h"
#include "solver/SolutionIo.h"

#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace ails::app {

double defaultSeconds(int numNodes) { return std::max(5.0, 0.1 * numNodes); }

CLI::App* addSolveCommand(CLI::App& app, SolveArgs& a) {
  CLI::App* cmd = app.add_subcommand("solve", "Solve a CVRPLIB instance with AILS");
  cmd->add_option("instance", a.instance, "CVRPLIB .vrp file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--time", a.seconds, "Stop after this many seconds")->check(positiveNumber())->group("Stopping");
  cmd->add_option("--iterations", a.iterations, "Stop after this many iterations (reproducible)")
      ->check(positiveNumber())
      ->group("Stopping");
  cmd->add_option("--target", a.target, "Stop once the cost is at or below this")->group("Stopping");
  cmd->footer(
      "With no --time or --iterations the run lasts n/10 seconds (n nodes), at least 5 s.\n"
      "The same --seed and --iterations give the identical solution.");
  cmd->add_option("--seed", a.seed, "Random seed")->capture_default_str();
  cmd->add_option("--bks", a.bestKnown, "Best-known cost for gaps (default: bks.csv or a .sol beside the instance)")
      ->check(positiveNumber());
  cmd->add_option("--out", a.out, "Write the solution as CVRPLIB .sol (default: print it on stdout)")->group("Output");
  cmd->add_option("--trace", a.trace, "Write (seconds, iteration, best cost) at each improvement as CSV")
      ->group("Output");
  cmd->add_option("--svg", a.svg, "Draw the routes of the best solution as SVG")->group("Output");
  cmd->add_flag("--json", a.json, "Print a JSON summary (with the routes) on stdout")->group("Output");
  cmd->add_flag("--quiet,-q", a.quiet, "No progress line")->group("Output");
  addSearchOptions(*cmd, a.search);
  return cmd;
}

namespace {

// --out, --trace, --svg. If --out cannot be written, the solution goes to stdout rather than being lost.
void writeOutputFiles(const SolveArgs& a, const solver::Instance& instance, const solver::SearchResult& result,
                      const solver::CheckReport& check, const ProgressLine& progress) {
  if (!a.out.empty()) {
    try {
      solver::writeSolution(a.out, result.best, check.cost);
    } catch (const solver::InputError&) {
      if (!a.json) std::cout << solver::formatSolution(result.best, check.cost) << std::flush;
      throw;
    }
  }
  if (!a.trace.empty()) writeTraceCsv(a.trace, progress.trace());
  if (!a.svg.empty()) {
    char title[160];
    std::snprintf(title, sizeof title, "%s  cost %s  %d routes", instance.name().c_str(),
                  solver::formatCost(check.cost).c_str(), check.routes);
    writeRouteMap(a.svg, instance, result.best, title);
  }
}

}  // namespace

int runSolve(const SolveArgs& a) {
  const solver::Instance instance = solver::readCvrplib(a.instance, a.search.readOptions());
  const auto ruins = makeRuins(a.search);
  const std::optional<double> bks = a.bestKnown ? a.bestKnown : lookUpBestKnown(a.instance, instance.name());

  solver::StopRule stop;
  stop.seconds = a.seconds;
  stop.iterations = a.iterations;
  stop.targetCost = a.target;
  if (!stop.seconds && !stop.iterations) stop.seconds = defaultSeconds(instance.numNodes());

  solver::NeighbourLists neighbours(instance, std::max(a.search.params.knnSize, a.search.params.varphi));
  solver::Ails ails(instance, neighbours, a.search.params, borrow(ruins), a.seed);
  ProgressLine progress(!a.quiet, bks);
  const solver::SearchResult result = ails.run(stop, &progress);
  progress.finish();

  const solver::CheckReport check = solver::checkSolution(instance, result.best, result.cost);
  if (!check.feasible) {
    std::string violations;
    for (const auto& v : check.violations) violations += "\n  " + v;
    throw std::logic_error("the checker rejects the solution found:" + violations);
  }
  const double ips = result.seconds > 0 ? result.iterations / result.seconds : 0;
  if (!a.quiet) {
    std::fprintf(stderr, "%s: cost %s", instance.name().c_str(), solver::formatCost(check.cost).c_str());
    if (bks)
      std::fprintf(stderr, "  gap %.3f%% (BKS %s)", gapPercent(check.cost, *bks), solver::formatCost(*bks).c_str());
    std::fprintf(stderr, "  routes %d  iterations %lld (%.0f/s)  time to best %.2fs of %.2fs  checked feasible\n",
                 check.routes, result.iterations, ips, result.secondsToBest, result.seconds);
  }
  if (!a.json && a.out.empty()) std::cout << solver::formatSolution(result.best, check.cost) << std::flush;
  try {
    writeOutputFiles(a, instance, result, check, progress);
  } catch (const solver::InputError& e) {
    if (!a.json) throw;
    // One document on stdout: the solution, and the error that came after it was found.
    nlohmann::json document = solutionDocument({instance, result, check, a.seed, bks});
    document["error"] = errorJson(kExitBadInput, e.what(), e.file(), e.line());
    std::cout << jsonLine(document) << std::endl;
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  }
  if (a.json) std::cout << jsonLine(solutionDocument({instance, result, check, a.seed, bks})) << std::endl;
  return 0;
}

}  // namespace ails::app

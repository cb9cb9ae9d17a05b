#include "app/BenchCommand.h"

#include "app/BenchPlan.h"
#include "app/BenchReport.h"
#include "app/OptionChecks.h"
#include "app/ProgressLine.h"
#include "app/Protocols.h"
#include "solver/Ails.h"
#include "solver/CvrplibReader.h"
#include "solver/InputError.h"
#include "solver/SolutionChecker.h"
#include "solver/SolutionIo.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include <unistd.h>

namespace ails::app {

namespace {

void execute(BenchRun& run, const BenchArgs& a) {
  try {
    const solver::Instance instance = solver::readCvrplib(run.path, a.search.readOptions());
    const auto ruins = makeRuins(a.search);
    solver::NeighbourLists neighbours(instance, std::max(a.search.params.knnSize, a.search.params.varphi));
    solver::Ails ails(instance, neighbours, a.search.params, borrow(ruins), run.seed);
    solver::StopRule stop;
    if (run.iterationBudget)
      stop.iterations = run.iterationBudget;
    else
      stop.seconds = run.budgetSeconds;
    ProgressLine recorder(false, run.bks);
    const solver::SearchResult result = ails.run(stop, &recorder);
    const solver::CheckReport check = solver::checkSolution(instance, result.best, result.cost);
    run.feasible = check.feasible;
    if (!check.feasible) run.error = check.violations.front();
    run.cost = check.cost;
    run.seconds = result.seconds;
    run.secondsToBest = result.secondsToBest;
    run.iterations = result.iterations;
    run.trace = recorder.trace();
  } catch (const std::exception& e) {
    run.error = e.what();
  }
}

}  // namespace

CLI::App* addBenchCommand(CLI::App& app, BenchArgs& a) {
  CLI::App* cmd = app.add_subcommand("bench", "Run a benchmark protocol of docs/BENCHMARK.md and print a table");
  cmd->add_option("--protocol,-p", a.protocol, "Q11, Q3, TRAIN10, X100, AGS or L1")->capture_default_str();
  cmd->add_option("--instance", a.instances, "Instance names or .vrp paths (instead of the protocol's list)");
  cmd->add_option("--instances-dir", a.instancesDir,
                  "Folder with X/, AGS/ and bks.csv (default: $AILS_INSTANCES, else ../shared/instances, "
                  "../../shared/instances or instances)");
  cmd->add_option("--factor", a.factor, "Seconds per unit of n (default: the protocol's, 0.1)")
      ->check(positiveNumber());
  CLI::Option* factor = cmd->get_option("--factor");
  CLI::Option* iterations = cmd->add_option("--iterations", a.iterations, "An iteration budget per run instead of time")
                                ->check(positiveNumber())
                                ->excludes(factor);
  cmd->add_option("--iterations-per-customer", a.iterationsPerCustomer,
                  "An iteration budget per run of this x n, n the instance's customers (as ails evolve's budgets), "
                  "instead of time")
      ->check(positiveNumber())
      ->excludes(factor)
      ->excludes(iterations);
  cmd->add_option("--seeds", a.seeds, "Seeds (default: 1..the protocol's seed count)")->delimiter(',');
  cmd->add_option("--jobs,-j", a.jobs, "Parallel runs (default: one per core)")->check(CLI::Range(1, 1024));
  cmd->add_option("--csv", a.csv, "Write one line per run as CSV");
  cmd->add_option("--markdown", a.markdown, "Also write the table to this file");
  cmd->add_option("--svg-dir", a.svgDir, "Draw each instance's convergence (gap vs time) as SVG here");
  cmd->add_flag("--list", a.list, "List the protocols and exit");
  addSearchOptions(*cmd, a.search);

  auto& side = a.side;
  CLI::Option* arm = cmd->add_option("--arm", side.arms,
                                     "NAME=ails2:DIR (AILS-II through DIR/run.sh), NAME=solve[:\"ARGS\"] (ails solve "
                                     "with ARGS added) or NAME=build:PATH[:\"ARGS\"] (PATH solve, another build "
                                     "of ails), repeatable; the first arm is the reference")
                         ->group("Side by side");
  CLI::Option* resume =
      cmd->add_option("--resume", side.resume, "Skip the runs already in this CSV, and go on writing it")
          ->group("Side by side");
  CLI::Option* fromCsv = cmd->add_option("--from-csv", side.fromCsv, "Print the report of this CSV, run nothing")
                             ->check(CLI::ExistingFile)
                             ->group("Side by side");
  cmd->add_option("--tie-tolerance", side.tieTolerance, "Gap difference (pp) that still counts as a tie")
      ->capture_default_str()
      ->check(nonNegativeNumber())
      ->group("Side by side");
  CLI::Option* timeout = cmd->add_option("--run-timeout", side.runTimeout,
                                         "Kill a run after this many seconds (default: 30 + 1.5 x the budget under a "
                                         "time budget, 3600 under an iteration budget); it counts as timed out")
                             ->check(positiveNumber())
                             ->group("Side by side");
  resume->needs(arm);
  timeout->needs(arm);
  fromCsv->excludes(arm)->excludes(resume)->excludes(cmd->get_option("--csv"));
  // Each arm carries its own solve options; the in-process runs' options do not apply to arms.
  for (CLI::Option* option : cmd->get_options())
    if (option->get_group() == "Search" || option->get_group() == "AILS parameters" || option->check_name("--jobs") ||
        option->check_name("--svg-dir"))
      arm->excludes(option), fromCsv->excludes(option);
  fromCsv->excludes(iterations)->excludes("--iterations-per-customer");
  cmd->footer(
      "Side by side, e.g.: ails bench -p Q11 --seeds 1,2 --arm ails2=ails2:../shared/anchors/ails2 --arm ours=solve "
      "--arm en=\"solve:--ruin heuristics/en.rh\" --csv q11-side.csv\n"
      "Every (instance, seed) is run by all arms at once, arm i pinned to core i mod the core count.");
  return cmd;
}

int runBench(const BenchArgs& a) {
  if (a.list) {
    for (const auto& p : protocols())
      std::cout << p.name << ": " << p.instances.size() << " instances, " << p.timeFactor << " x n s, " << p.seeds
                << " seed(s) - " << p.use << '\n';
    return 0;
  }
  const BenchSelection selection{a.protocol, a.instances,  a.instancesDir,         a.factor,
                                 a.seeds,    a.iterations, a.iterationsPerCustomer};
  if (!a.side.arms.empty() || !a.side.fromCsv.empty()) {
    ArmBenchOptions side = a.side;
    side.csv = a.csv, side.markdown = a.markdown;
    if (!side.fromCsv.empty()) return printArmReport(side);
    return runArmBench(selection, side);
  }
  makeRuins(a.search);  // reject unknown heuristics before starting
  const BenchPlan plan = planBench(selection);

  std::vector<BenchRun> runs;
  for (const PlannedInstance& instance : plan.instances)
    for (unsigned seed : plan.seeds) {
      BenchRun r;
      r.name = instance.name, r.path = instance.path, r.seed = seed;
      r.n = instance.n;
      r.budgetSeconds = plan.budgetSeconds(instance);
      if (plan.unit() == BudgetUnit::Iterations) r.iterationBudget = std::llround(plan.budget(instance));
      r.bks = instance.bks;
      runs.push_back(r);
    }
  // Longest runs first, so that the parallel runs end together.
  std::vector<std::size_t> order(runs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](auto x, auto y) { return runs[x].budgetSeconds > runs[y].budgetSeconds; });

  const int jobs = a.jobs ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::atomic<std::size_t> next{0};
  std::atomic<int> finished{0};
  std::mutex mutex;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::vector<double> startedAt(runs.size(), -1);
  // Budget still to spend: runs not started in full, running ones in part.
  auto timeLeft = [&](double now) {
    double left = 0;
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (!runs[i].done) left += std::max(0.0, runs[i].budgetSeconds - (startedAt[i] < 0 ? 0 : now - startedAt[i]));
    return left / jobs;
  };

  std::vector<std::thread> workers;
  for (int w = 0; w < jobs; ++w)
    workers.emplace_back([&] {
      for (std::size_t k; (k = next.fetch_add(1)) < order.size();) {
        {
          std::lock_guard lock(mutex);
          startedAt[order[k]] = elapsed();
        }
        execute(runs[order[k]], a);
        std::lock_guard lock(mutex);
        runs[order[k]].done = true;
        ++finished;
      }
    });
  std::fprintf(stderr, "bench %s: %zu runs on %d jobs, instances from %s\n", plan.label.c_str(), runs.size(), jobs,
               plan.instancesDir.c_str());
  const bool terminal = isatty(2);
  double lastPrint = -100;
  while (finished.load() < static_cast<int>(runs.size())) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const double t = elapsed();
    if (!terminal && t - lastPrint < 30) continue;
    lastPrint = t;
    std::lock_guard lock(mutex);
    std::fprintf(stderr, "%s  %d of %zu runs done, elapsed %s, about %s left%s", terminal ? "\r" : "", finished.load(),
                 runs.size(), formatClock(t).c_str(),
                 plan.unit() == BudgetUnit::Iterations ? "?" : formatClock(timeLeft(t)).c_str(),
                 terminal ? "\x1b[K" : "\n");
  }
  for (auto& w : workers) w.join();
  std::fprintf(stderr, "%sdone in %s\n", terminal ? "\n" : "", formatClock(elapsed()).c_str());

  std::ostringstream title;
  title << plan.label << ": " << plan.describeBudget() << ", seeds";
  for (unsigned s : plan.seeds) title << ' ' << s;
  title << ", ruin";
  for (const auto& r : a.search.ruins) title << ' ' << r;
  const std::string markdown = benchTable(runs, title.str());
  std::cout << markdown;
  if (!a.markdown.empty()) std::ofstream(a.markdown) << markdown;
  if (!a.csv.empty()) writeBenchCsv(a.csv, runs);
  if (!a.svgDir.empty()) drawBenchCurves(a.svgDir, runs);
  const bool allFeasible = std::all_of(runs.begin(), runs.end(), [](const BenchRun& r) { return r.feasible; });
  return allFeasible ? 0 : 1;
}

}  // namespace ails::app

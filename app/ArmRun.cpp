#include "app/ArmRun.h"

#include "app/Ails2Output.h"
#include "app/BestKnown.h"
#include "solver/CvrplibReader.h"
#include "solver/SolutionChecker.h"
#include "solver/SolutionIo.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace ails::app {
namespace fs = std::filesystem;

namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string filePath(const ArmTask& task, const char* suffix) {
  return (fs::path(task.workDir) / (task.arm->name + suffix)).string();
}

ChildCommand withFiles(const ArmTask& task, std::vector<std::string> argv, double timeout) {
  return {std::move(argv), task.cpu, timeout, filePath(task, ".out"), filePath(task, ".err")};
}

std::vector<std::string> solveCommand(const ArmTask& task, std::vector<std::string> stopping) {
  const std::string& ails = task.arm->executable.empty() ? task.ails : task.arm->executable;
  std::vector<std::string> argv{ails, "solve", task.instance->path};
  argv.insert(argv.end(), stopping.begin(), stopping.end());
  for (const std::string& word : {std::string("--seed"), std::to_string(task.seed), std::string("--out"),
                                  filePath(task, ".sol"), std::string("--json"), std::string("--quiet")})
    argv.push_back(word);
  argv.insert(argv.end(), task.arm->solveArgs.begin(), task.arm->solveArgs.end());
  return argv;
}

std::vector<std::string> ails2Command(const ArmTask& task, double limit) {
  const std::string bks = task.instance->bks ? number(*task.instance->bks) : "0";  // 0: never stops early
  return {(fs::path(task.arm->ails2Dir) / "run.sh").string(), task.instance->path, bks, number(limit)};
}

RunRecord emptyRecord(const ArmTask& task, const ChildOutcome& outcome) {
  RunRecord r;
  r.arm = task.arm->name;
  r.instance = task.instance->name;
  r.seed = task.seed;
  r.budget = task.budget;
  r.budgetUnit = task.unit;
  r.seconds = outcome.seconds;
  return r;
}

void setCost(RunRecord& r, const ArmTask& task, double cost) {
  r.cost = cost;
  if (task.instance->bks) r.gap = gapPercent(cost, *task.instance->bks);
}

// Returns false, with the record filled in, when the child did not end normally.
bool endedNormally(RunRecord& r, const ArmTask& task, const ChildOutcome& outcome) {
  if (outcome.succeeded()) return true;
  r.status = outcome.timedOut ? RunStatus::TimedOut : RunStatus::Failed;
  r.note = outcome.describe();
  const std::string why = outcome.started ? firstLine(readFileText(filePath(task, ".err"))) : "";
  if (!why.empty()) r.note += ": " + why;
  return false;
}

void readSolveResult(RunRecord& r, const ArmTask& task) {
  const auto& args = task.arm->solveArgs;
  const bool rounded = std::find(args.begin(), args.end(), "--no-round") == args.end();
  const solver::Instance instance = solver::readCvrplib(task.instance->path, {rounded});
  const solver::SolutionFile file = solver::readSolution(filePath(task, ".sol"));
  const solver::CheckReport check = solver::checkSolution(instance, file.solution, file.cost);
  r.checked = true;
  r.feasible = check.feasible;
  if (!check.feasible) {
    r.status = RunStatus::Infeasible;
    r.cost = check.cost;
    r.note = check.violations.front();
    return;
  }
  r.status = RunStatus::Ok;
  setCost(r, task, check.cost);
  try {
    const auto document = nlohmann::json::parse(readFileText(filePath(task, ".out")));
    // ails-solution/1 has a "summary"; an arm's older `ails` printed the same fields at the top.
    const auto& summary = document.contains("summary") ? document.at("summary") : document;
    r.iterations = summary.at("iterations").get<long long>();
    r.searchSeconds = summary.at("seconds").get<double>();
  } catch (const std::exception&) {
    r.note = "no JSON summary on stdout: iterations unknown";
  }
}

void readAils2Result(RunRecord& r, const ArmTask& task) {
  const auto improvements = parseAils2Output(readFileText(filePath(task, ".out")));
  const auto best = bestWithinBudget(improvements, task.budget);
  if (!best) {
    r.status = RunStatus::NoSolution;
    r.note = improvements.empty()
                 ? "no solution line in its output"
                 : "its first solution came after the budget, at " + number(improvements.front().seconds) + " s";
    return;
  }
  r.status = RunStatus::Ok;
  r.feasible = true;  // as AILS-II claims: it prints no routes to check
  setCost(r, task, best->cost);
  r.note =
      "cost as AILS-II printed it (no routes to check), its best within the budget by its own clock; it has no seed "
      "option, so its seeds are independent runs";
}

}  // namespace

double defaultTimeout(double budget, BudgetUnit unit) { return unit == BudgetUnit::Seconds ? 30 + 1.5 * budget : 3600; }

ChildCommand armCommand(const ArmTask& task) {
  // AILS-II's run.sh takes a time limit only; runArmBench refuses it an iteration budget.
  if (task.arm->kind == ArmSpec::Kind::Ails2) return withFiles(task, ails2Command(task, task.budget), task.timeout);
  const std::vector<std::string> stopping =
      task.unit == BudgetUnit::Seconds
          ? std::vector<std::string>{"--time", number(task.budget)}
          : std::vector<std::string>{"--iterations", std::to_string(std::llround(task.budget))};
  return withFiles(task, solveCommand(task, stopping), task.timeout);
}

ChildCommand armTrialCommand(const ArmTask& task) {
  // Compiling AILS-II's Java sources on a slow machine can take a minute.
  if (task.arm->kind == ArmSpec::Kind::Ails2) return withFiles(task, ails2Command(task, 0), 300);
  return withFiles(task, solveCommand(task, {"--iterations", "1"}), 300);
}

RunRecord armRecord(const ArmTask& task, const ChildOutcome& outcome) {
  RunRecord r = emptyRecord(task, outcome);
  if (!endedNormally(r, task, outcome)) return r;
  try {
    if (task.arm->kind == ArmSpec::Kind::Ails2)
      readAils2Result(r, task);
    else
      readSolveResult(r, task);
  } catch (const std::exception& e) {
    r.status = RunStatus::Failed;
    r.feasible = r.checked = false;
    r.note = std::string("cannot read its result: ") + e.what();
  }
  return r;
}

}  // namespace ails::app

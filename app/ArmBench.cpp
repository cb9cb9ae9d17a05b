#include "app/ArmBench.h"

#include "app/ArmRun.h"
#include "app/ArmSpec.h"
#include "app/PairedReport.h"
#include "app/RunCsv.h"
#include "app/Scheduling.h"
#include "solver/InputError.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace ails::app {
namespace fs = std::filesystem;

namespace {

// A folder of its own for the children's files, removed when the comparison ends.
class WorkDir {
 public:
  WorkDir() {
    std::string pattern = (fs::temp_directory_path() / "ails-bench-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw solver::InputError("cannot create a folder under " + pattern);
    path_ = pattern;
  }
  ~WorkDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  fs::path sub(const std::string& name) const {
    fs::create_directories(path_ / name);
    return path_ / name;
  }

 private:
  fs::path path_;
};

struct Step {
  const PlannedInstance* instance;
  unsigned seed;
};

bool hasRun(const std::vector<RunRecord>& records, const std::string& arm, const std::string& instance, unsigned seed) {
  return std::any_of(records.begin(), records.end(),
                     [&](const RunRecord& r) { return r.arm == arm && r.instance == instance && r.seed == seed; });
}

// Runs of an earlier comparison are reused only under the same budgets, in the same unit.
void checkResumedBudgets(const std::vector<RunRecord>& records, const BenchPlan& plan, const std::string& file) {
  for (const RunRecord& r : records)
    for (const PlannedInstance& instance : plan.instances) {
      const double budget = plan.budget(instance);
      if (r.instance == instance.name && (r.budgetUnit != plan.unit() || std::abs(r.budget - budget) > 1e-6 * budget))
        throw solver::InputError(file + ": " + r.instance + " was run with a budget of " +
                                 describeBudget(r.budget, r.budgetUnit) + ", this comparison gives it " +
                                 describeBudget(budget, plan.unit()) + "; use another CSV");
    }
}

std::vector<ArmTask> tasksFor(const std::vector<ArmSpec>& arms, const PlannedInstance& instance, unsigned seed,
                              const BenchPlan& plan, const ArmBenchOptions& options, const std::string& ails,
                              const fs::path& dir, const std::vector<int>& cpus) {
  const double budget = plan.budget(instance);
  const double timeout = options.runTimeout.value_or(defaultTimeout(budget, plan.unit()));
  std::vector<ArmTask> tasks;
  for (std::size_t i = 0; i < arms.size(); ++i)
    tasks.push_back(
        {&arms[i], &instance, seed, budget, plan.unit(), timeout, ails, dir.string(), cpus[i % cpus.size()]});
  return tasks;
}

// One untimed trial of every arm before the benchmark, so that a bad arm stops it at once.
void tryArms(const std::vector<ArmSpec>& arms, const BenchPlan& plan, const ArmBenchOptions& options,
             const std::string& ails, const WorkDir& work, const std::vector<int>& cpus) {
  std::fprintf(stderr, "trying every arm once on %s (untimed)\n", plan.instances.front().name.c_str());
  const auto tasks = tasksFor(arms, plan.instances.front(), 1, plan, options, ails, work.sub("trial"), cpus);
  std::vector<ChildCommand> commands;
  for (const ArmTask& task : tasks) commands.push_back(armTrialCommand(task));
  const auto outcomes = runTogether(commands);
  for (std::size_t i = 0; i < arms.size(); ++i)
    if (!outcomes[i].succeeded()) {
      std::string why = outcomes[i].describe();
      if (outcomes[i].started) why += ": " + firstLine(readFileText(commands[i].stderrPath));
      throw solver::InputError("--arm " + arms[i].name + "=" + arms[i].spec + " does not run: " + why);
    }
}

std::string describeRun(const RunRecord& r) {
  if (!r.ok()) return r.arm + " " + statusName(r.status);
  char text[96];
  if (r.gap)
    std::snprintf(text, sizeof text, "%s %.3f %%", r.arm.c_str(), *r.gap);
  else
    std::snprintf(text, sizeof text, "%s cost %.0f", r.arm.c_str(), *r.cost);
  return text;
}

std::string titleOf(const BenchPlan& plan, const std::vector<ArmSpec>& arms) {
  std::ostringstream title;
  title << plan.label << " side by side: " << plan.describeBudget() << ", seeds";
  for (unsigned s : plan.seeds) title << ' ' << s;
  title << "; arms";
  for (const ArmSpec& arm : arms)
    title << (&arm == &arms.front() ? " " : ", ") << arm.name << " = `" << arm.spec << '`';
  return title.str();
}

// The steps (instance, seed) not yet run by every arm, seed by seed over all instances, so that
// drift in machine speed touches every instance and a comparison cut short has every instance
// for the first seeds.
std::vector<Step> stepsToRun(const BenchPlan& plan, const std::vector<ArmSpec>& arms,
                             const std::vector<RunRecord>& records) {
  std::vector<Step> steps;
  for (unsigned seed : plan.seeds)
    for (const PlannedInstance& instance : plan.instances)
      if (!std::all_of(arms.begin(), arms.end(),
                       [&](const ArmSpec& arm) { return hasRun(records, arm.name, instance.name, seed); }))
        steps.push_back({&instance, seed});
  return steps;
}

// All arms at once on one step; the records replace any earlier ones of the step (a new arm was added).
void runStep(const Step& step, const BenchPlan& plan, const ArmBenchOptions& options, const std::vector<ArmSpec>& arms,
             const std::string& ails, const fs::path& dir, const std::vector<int>& cpus,
             std::vector<RunRecord>& records) {
  const auto tasks = tasksFor(arms, *step.instance, step.seed, plan, options, ails, dir, cpus);
  std::vector<ChildCommand> commands;
  for (const ArmTask& task : tasks) commands.push_back(armCommand(task));
  const auto outcomes = runTogether(commands);
  std::erase_if(records, [&](const RunRecord& r) {
    return r.instance == step.instance->name && r.seed == step.seed &&
           std::any_of(arms.begin(), arms.end(), [&](const ArmSpec& arm) { return arm.name == r.arm; });
  });
  for (std::size_t i = 0; i < tasks.size(); ++i) records.push_back(armRecord(tasks[i], outcomes[i]));
  std::error_code ignored;
  fs::remove_all(dir, ignored);
}

// Under a time budget, the budgets left; under an iteration budget, the time so far per iteration of budget
// (known after the first step) times the iterations left.
class TimeLeft {
 public:
  TimeLeft(const BenchPlan& plan, const std::vector<Step>& steps) : plan_(plan) {
    for (const Step& step : steps) left_ += plan.budget(*step.instance);
  }
  void stepDone(const Step& step) {
    left_ -= plan_.budget(*step.instance);
    done_ += plan_.budget(*step.instance);
  }
  // "about 120 s left", or "time left unknown" before the first iteration-budgeted step.
  std::string describe(double elapsed) const {
    char text[64];
    if (plan_.unit() == BudgetUnit::Iterations && done_ == 0) return "time left unknown";
    const double seconds = plan_.unit() == BudgetUnit::Seconds ? left_ : elapsed / done_ * left_;
    std::snprintf(text, sizeof text, "about %.0f s left", seconds);
    return text;
  }

 private:
  const BenchPlan& plan_;
  double left_ = 0, done_ = 0;
};

int finish(const std::vector<RunRecord>& records, const PairedReportOptions& report, const std::string& markdown) {
  // The report is made from the CSV's text, so that --from-csv prints the same one.
  const std::vector<RunRecord> asWritten = parseRunCsv(runCsvText(records), "(runs)");
  const std::string text = pairedReport(asWritten, report);
  std::cout << text;
  if (!markdown.empty()) std::ofstream(markdown) << text;
  const auto& arms = report.arms.empty() ? armsInOrder(asWritten) : report.arms;
  const bool allOk = std::all_of(asWritten.begin(), asWritten.end(), [&](const RunRecord& r) {
    return r.ok() || std::find(arms.begin(), arms.end(), r.arm) == arms.end();
  });
  return allOk ? 0 : 1;
}

}  // namespace

int runArmBench(const BenchSelection& selection, const ArmBenchOptions& options) {
  const std::vector<ArmSpec> arms = parseArmSpecs(options.arms);
  const BenchPlan plan = planBench(selection);
  if (plan.instances.empty()) throw solver::InputError("no instances to run");
  for (const ArmSpec& arm : arms)
    if (arm.kind == ArmSpec::Kind::Ails2 && plan.unit() == BudgetUnit::Iterations)
      throw solver::InputError("--arm " + arm.name +
                               ": AILS-II's run.sh takes a time limit only; iteration budgets are for solve and build "
                               "arms (use --factor)");
    else if (arm.kind == ArmSpec::Kind::Ails2 && !fs::exists(fs::path(arm.ails2Dir) / "run.sh"))
      throw solver::InputError("--arm " + arm.name + ": " + arm.ails2Dir + "/run.sh not found");
    else if (!arm.executable.empty() && !fs::is_regular_file(arm.executable))
      throw solver::InputError("--arm " + arm.name + ": " + arm.executable + " is not a file");
  const std::string ails = fs::read_symlink("/proc/self/exe").string();
  const std::string csv = options.csv.empty() ? options.resume : options.csv;

  std::vector<RunRecord> records;
  if (!options.resume.empty() && fs::exists(options.resume)) {
    records = readRunCsv(options.resume);
    checkResumedBudgets(records, plan, options.resume);
  } else if (!options.resume.empty()) {
    std::fprintf(stderr, "%s does not exist yet: starting a new comparison\n", options.resume.c_str());
  }

  const AutogroupPriority priority;
  if (!priority.error().empty())
    std::fprintf(stderr, "warning: no higher priority for the benchmark (%s); going on\n", priority.error().c_str());
  const std::vector<int> cpus = usableCpus();
  if (arms.size() > cpus.size())
    std::fprintf(stderr, "warning: %zu arms on %zu cores: some arms share a core, which slows both\n", arms.size(),
                 cpus.size());

  const std::vector<Step> steps = stepsToRun(plan, arms, records);
  TimeLeft timeLeft(plan, steps);
  std::fprintf(stderr, "side by side: arms %zu, (instance, seed) steps to run %zu (done before %zu), %s\n", arms.size(),
               steps.size(), plan.instances.size() * plan.seeds.size() - steps.size(), timeLeft.describe(0).c_str());

  WorkDir work;
  if (!steps.empty()) tryArms(arms, plan, options, ails, work, cpus);
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Step& step = steps[k];
    runStep(step, plan, options, arms, ails, work.sub("step-" + std::to_string(k)), cpus, records);
    if (!csv.empty()) writeRunCsv(csv, records);
    std::string line;
    for (std::size_t i = records.size() - arms.size(); i < records.size(); ++i)
      line += (line.empty() ? "" : ", ") + describeRun(records[i]);
    timeLeft.stepDone(step);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "[%zu/%zu] %s seed %u: %s (elapsed %.0f s, %s)\n", k + 1, steps.size(),
                 step.instance->name.c_str(), step.seed, line.c_str(), elapsed, timeLeft.describe(elapsed).c_str());
  }
  if (!csv.empty() && steps.empty()) writeRunCsv(csv, records);

  PairedReportOptions report{titleOf(plan, arms), {}, options.tieTolerance};
  for (const ArmSpec& arm : arms) report.arms.push_back(arm.name);
  return finish(records, report, options.markdown);
}

int printArmReport(const ArmBenchOptions& options) {
  const std::vector<RunRecord> records = readRunCsv(options.fromCsv);
  return finish(records, {fs::path(options.fromCsv).filename().string(), {}, options.tieTolerance}, options.markdown);
}

}  // namespace ails::app

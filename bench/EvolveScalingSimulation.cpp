// How many evaluator slots can one coordinator keep busy? Replays a recorded
// offline `ails evolve` run with the real coordinator (generation,
// screening, RunQueue, CandidateJudge, archive writes) and a simulated
// runner of S slots whose runs take the time they took when recorded and
// return the recorded results. The evaluation span is simulated time; the
// coordinator's own work is real and measured. Runs past a verdict were
// never recorded (a one-thread run does not make them): they get their
// instance's mean duration, and a verdict never needs their result.
//
//   evolve_scaling_simulation docs/evolve-train10/train.sqlite --slots 2,16,64,256,1024 [--time-scale 3.4]

#include "app/ErrorReporting.h"
#include "app/Version.h"
#include "evolve/Archive.h"
#include "evolve/Evolution.h"
#include "evolve/OfflineGenerator.h"
#include "solver/InputError.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <queue>

namespace ails::evolve {
namespace {

struct Recorded {
  std::map<long long, std::string> sources;             // candidate -> source
  std::map<std::pair<long long, int>, JobResult> runs;  // (candidate, job) -> result
  std::map<int, double> meanSeconds;                    // job -> mean duration
};

Recorded load(const Archive& archive) {
  Recorded r;
  for (const auto& c : archive.candidates()) r.sources[c.id] = c.source;
  std::map<int, std::pair<double, int>> sums;
  for (const auto& e : archive.allEvaluations()) {
    r.runs[{e.candidate, e.job}] = e.result;
    sums[e.job].first += e.result.seconds;
    ++sums[e.job].second;
  }
  for (const auto& [job, s] : sums) r.meanSeconds[job] = s.first / s.second;
  return r;
}

class SimulatedRunner final : public JobRunner {
 public:
  SimulatedRunner(const Recorded& recorded, int slots, double timeScale)
      : recorded_(recorded), slots_(slots), timeScale_(timeScale) {}

  RunnerStep step(const TaskSource& next, std::chrono::milliseconds) override {
    while (static_cast<int>(running_.size()) < slots_) {
      std::optional<EvaluationTask> task = next();
      if (!task) break;
      if (recorded_.sources.at(task->candidate) != task->source->text)
        throw std::runtime_error("the replay made another candidate #" + std::to_string(task->candidate));
      const auto it = recorded_.runs.find({task->candidate, task->job});
      const double seconds =
          timeScale_ * (it != recorded_.runs.end() ? it->second.seconds : recorded_.meanSeconds.at(task->job));
      busySeconds_ += seconds;
      running_.push({clock_ + seconds, *task});
    }
    RunnerStep out;
    if (running_.empty()) return out;
    clock_ = running_.top().finish;
    while (!running_.empty() && running_.top().finish == clock_) {
      const EvaluationTask& t = running_.top().task;
      const auto it = recorded_.runs.find({t.candidate, t.job});
      JobResult result;
      if (it != recorded_.runs.end())
        result = it->second;
      else
        result.error = "not recorded";  // a verdict that needs it would make the candidate faulty: counted below
      out.finished.push_back({t.candidate, t.job, result});
      running_.pop();
    }
    return out;
  }
  int slots() const override { return slots_; }
  int inFlight() const override { return static_cast<int>(running_.size()); }
  double clock() const { return clock_; }
  double busySeconds() const { return busySeconds_; }

 private:
  struct Running {
    double finish;
    EvaluationTask task;
    bool operator<(const Running& o) const { return finish > o.finish; }  // earliest on top
  };
  const Recorded& recorded_;
  int slots_;
  double timeScale_;
  std::priority_queue<Running> running_;
  double clock_ = 0;
  double busySeconds_ = 0;
};

int simulate(const std::string& recordedPath, int generations, const std::vector<int>& slotCounts, double timeScale) {
  const Archive recordedArchive = Archive::openReadOnly(recordedPath);
  const Recorded recorded = load(recordedArchive);
  EvolveConfig config = configFromJson(recordedArchive.config());
  if (generations >= 0) config.generations = std::min(config.generations, generations);
  double recordedRunSeconds = 0;
  for (const auto& [key, r] : recorded.runs) recordedRunSeconds += timeScale * r.seconds;
  std::printf("recorded run %s: generations 0-%d replayed, mean run %.2f s (recorded durations x %.2f)\n\n",
              recordedPath.c_str(), config.generations, recordedRunSeconds / static_cast<double>(recorded.runs.size()),
              timeScale);
  std::printf(
      "| slots | evaluation span (simulated) | coordinator (real) | total | speed-up | slot use | runs made | not "
      "needed | coordinator CPU per run | slots one coordinator feeds |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  double firstTotal = 0;
  for (int slots : slotCounts) {
    const std::string path =
        (std::filesystem::temp_directory_path() / ("ails-scaling-" + std::to_string(slots) + ".sqlite")).string();
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    Archive archive = Archive::create(path, toJson(config));
    OfflineGenerator generator;
    SimulatedRunner* runner = nullptr;
    Evolution evolution(archive, config, generator, nullptr, 1, [&](const TrainingSet&, const EvolveConfig&) {
      auto r = std::make_unique<SimulatedRunner>(recorded, slots, timeScale);
      runner = r.get();
      return r;
    });
    const double cpuStart = threadCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    evolution.run();
    const double real = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = threadCpuSeconds() - cpuStart;
    int diverged = 0;
    for (const auto& c : archive.candidates())
      if (c.diagnostics.find("not recorded") != std::string::npos) ++diverged;
    if (diverged > 0) std::printf("warning: %d candidates needed a run that was not recorded\n", diverged);
    const EvaluationStats& s = evolution.evaluationStats();
    const double span = runner->clock();
    const double total = span + real;  // as if the coordinator's work never overlapped the runs
    if (firstTotal == 0) firstTotal = total;
    const double perRun = s.loopCpuSeconds / static_cast<double>(std::max<long long>(1, s.runsMade));
    std::printf(
        "| %d | %.0f s | %.0f s (%.0f s CPU) | %.0f s | %.1fx | %.0f %% | %lld | %lld (%.0f %%) | %.0f us | %.0f |\n",
        slots, span, real, cpu, total, firstTotal / total,
        100.0 * runner->busySeconds() / (slots * std::max(span, 1e-9)), s.runsMade, s.runsNotNeeded,
        100.0 * static_cast<double>(s.runsNotNeeded) / static_cast<double>(std::max<long long>(1, s.runsMade)),
        1e6 * perRun, (recordedRunSeconds / static_cast<double>(recorded.runs.size())) / perRun);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace
}  // namespace ails::evolve

int main(int argc, char** argv) {
  CLI::App app{"Replays a recorded offline evolution with the real coordinator and S simulated evaluator slots"};
  std::string recorded;
  int generations = -1;
  std::vector<int> slots{2, 16, 64, 256, 1024};
  app.add_option("archive", recorded, "A recorded offline `ails evolve` archive")->required()->check(CLI::ExistingFile);
  app.add_option("--generations", generations, "Replay generations 0..N only");
  app.add_option("--slots", slots, "Slot counts to simulate")->delimiter(',');
  double timeScale = 1;
  app.add_option("--time-scale", timeScale,
                 "Multiply the recorded run durations (e.g. to stand for a longer iteration budget)")
      ->check(CLI::PositiveNumber);
  app.set_version_flag("--version", ails::app::versionText("evolve_scaling_simulation"));
  return ails::app::runReportingErrors([&] {
    if (const auto end = ails::app::parseCommandLine(app, argc, argv)) return *end;
    return ails::evolve::simulate(recorded, generations, slots, timeScale);
  });
}

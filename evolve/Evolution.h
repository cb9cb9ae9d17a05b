#pragma once
// The evolution loop (paper, "LLM-driven AHD"; EoH's generational scheme):
// generation 0 is the seed heuristics plus O1 samples; each later generation
// asks each operator for offspring from parents drawn from the population,
// screens them (check, duplicate by canonical form and by probe signature,
// probe faults, optional pre-screen vote), evaluates the rest run by run on
// a runner (threads, or MPI ranks) with the paper's early stopping, each
// verdict taken from the runs in job order, and keeps the best with some
// diversity.
//
// Every random choice is drawn from a stream keyed by (run seed, generation,
// slot), and the fitness uses an iteration budget, so a run is a function of
// its configuration (and, with an LLM, of the answers, which the archive
// records): a killed run resumes exactly, and a replay reproduces it.

#include "evolve/Archive.h"
#include "evolve/CandidateJudge.h"
#include "evolve/EvolveConfig.h"
#include "evolve/Generator.h"
#include "evolve/JobRunner.h"
#include "evolve/Probe.h"

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ails::evolve {

// The pre-screen: how many of `votes` judges expect `candidate` to beat `worst`.
class Prescreener {
 public:
  virtual ~Prescreener() = default;
  virtual int votesFor(const GenerationRequest& request, const std::string& candidate, const ParentInfo& worst,
                       int votes) = 0;
};

struct EvolutionProgress {
  int generation = 0;
  int generations = 0;
  int done = 0;    // candidates settled in this generation
  int queued = 0;  // candidates of this generation still being evaluated
  int totalCandidates = 0;
  std::optional<double> best;   // best fitness so far
  std::optional<double> worst;  // worst fitness in the current population
  long long tokens = 0;
  double cpuSeconds = 0;   // evaluation CPU time, all sessions of the run
  double secondsLeft = 0;  // an estimate
};

struct EvolutionHooks {
  std::function<void(const EvolutionProgress&)> progress;  // called from the loop's thread
  std::function<long long()> tokens;
};

// What the evaluation loop did in this session.
struct EvaluationStats {
  long long runsMade = 0;       // results that came back
  long long runsNotNeeded = 0;  // made ahead of a verdict that did not need them (see RunQueue)
  double notNeededCpuSeconds = 0;
  double loopCpuSeconds = 0;    // of the loop's own thread, waiting included
  double resultCpuSeconds = 0;  // of that, storing the runs and judging
};

// Where the runs happen; by default `workers` threads of this process.
using RunnerFactory = std::function<std::unique_ptr<JobRunner>(const TrainingSet&, const EvolveConfig&)>;

class Evolution {
 public:
  Evolution(Archive& archive, EvolveConfig config, Generator& generator, Prescreener* prescreener, int workers,
            RunnerFactory runnerFactory = {});
  ~Evolution();
  // Runs (or continues) until the last generation's population is stored.
  void run(const EvolutionHooks& hooks = {});
  // Stop after the evaluations under way (a signal handler may call this).
  void requestStop() { stop_ = true; }
  const EvaluationStats& evaluationStats() const { return stats_; }

 private:
  struct Member {
    CandidateRecord record;
    std::shared_ptr<const dsl::CheckedProgram> program;
  };

  std::vector<Member> loadPopulation(int generation);
  void produce(int generation, const std::vector<Member>& population);
  void screen(int generation, const std::vector<Member>& population);
  void evaluate(int generation, const std::vector<Member>& population, const EvolutionHooks& hooks);
  // Searches of earlier generations by what their first instance's runs found (see trajectoryKey).
  Trajectories earlierTrajectories(int generation) const;
  std::vector<long long> updatePopulation(int generation, const std::vector<Member>& previous);
  GenerationRequest request(int generation, int slot, const std::vector<Member>& population) const;
  void report(const EvolutionHooks& hooks, int generation, int done, int queued, std::optional<double> worst);

  Archive& archive_;
  EvolveConfig config_;
  Generator& generator_;
  Prescreener* prescreener_;
  int workers_;
  RunnerFactory runnerFactory_;
  std::unique_ptr<TrainingSet> training_;
  std::unique_ptr<ProbeSet> probes_;
  std::unique_ptr<JobRunner> runner_;  // after training_, which it uses
  EvaluationStats stats_;
  std::atomic<bool> stop_{false};
};

// The seed of the early-stop draws of the candidate in (generation, slot) of the run seeded `runSeed`.
std::uint64_t earlyStopSeed(std::uint64_t runSeed, int generation, int slot);

// The identity of a heuristic: its canonical text under a fixed name.
std::string identityOf(const dsl::CheckedProgram& program);

}  // namespace ails::evolve

#pragma once
// Rank 0's side of an MPI evaluation: the runner that hands runs to the
// evaluator ranks as they free up (each has one slot per thread) and
// takes their results. A rank that sends nothing for the timeout (dead,
// stopped, cut off) is taken as lost: its runs are handed back to be given
// to others, and whatever it sends later is dropped.

#include "evolve/EvolveConfig.h"
#include "evolve/JobRunner.h"
#include "evolve/mpi/Session.h"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <list>
#include <set>
#include <thread>
#include <vector>

namespace ails::evolve::mpi {

struct CoordinatorOptions {
  int threadsPerEvaluator = 0;  // 0: each evaluator's share of its node's cores
  double timeoutSeconds = 60;
  double heartbeatSeconds = 2;
};

// Message counts and sizes, for the scaling figures.
struct CoordinatorStats {
  int evaluators = 0;  // ranks that started
  int lostEvaluators = 0;
  int threads = 0;      // slots over all evaluators
  long long tasks = 0;  // runs handed out
  long long taskBytes = 0;
  long long sourcesSent = 0;
  long long sourceBytes = 0;  // of the task messages that carried a source
  long long results = 0;
  long long resultBytes = 0;
  long long lostRuns = 0;         // handed back after their rank was lost
  double dispatchCpuSeconds = 0;  // choosing, encoding and sending tasks
  double receiveCpuSeconds = 0;   // receiving and decoding messages
  double idleCpuSeconds = 0;      // polling when nothing had come
};

class Coordinator final : public JobRunner {
 public:
  // Sends the configuration and waits (up to the timeout) for every
  // evaluator to load the training set; throws InputError when none can.
  Coordinator(Session& session, const EvolveConfig& config, const CoordinatorOptions& options);
  ~Coordinator() override;

  RunnerStep step(const TaskSource& next, std::chrono::milliseconds wait) override;
  int slots() const override { return stats_.threads; }
  int inFlight() const override;
  const CoordinatorStats& stats() const { return stats_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Evaluator {
    int rank = 0;
    int threads = 0;
    std::string host;
    bool alive = false;
    Clock::time_point lastHeard;
    std::vector<EvaluationTask> running;
    std::set<std::uint64_t> programsSent;
  };
  struct PendingSend {
    std::vector<char> bytes;
    MPI_Request request;
  };

  void receive(RunnerStep& out);
  void dropSilent(RunnerStep& out);
  void lose(Evaluator& e, const std::string& why, RunnerStep* out);
  void send(int rank, int tag, std::vector<char> bytes);
  void completeSends();
  void beat();

  Session& session_;
  CoordinatorOptions options_;
  std::vector<Evaluator> evaluators_;  // index = rank - 1
  std::list<PendingSend> sends_;       // buffers stay put until their send completes
  std::vector<std::atomic<bool>> aliveForBeats_;
  std::atomic<bool> closing_{false};
  std::thread heartbeats_;
  CoordinatorStats stats_;
  std::size_t nextRank_ = 0;  // round robin over evaluators when filling slots
};

}  // namespace ails::evolve::mpi

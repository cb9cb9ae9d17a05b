#include "evolve/mpi/EvaluatorRank.h"

#include "evolve/EvolveConfig.h"
#include "evolve/LocalRunner.h"
#include "evolve/mpi/Messages.h"

#include <mpi.h>
#include <sched.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <memory>
#include <thread>

namespace ails::evolve::mpi {
namespace {

using Clock = std::chrono::steady_clock;

struct Message {
  int tag = 0;
  std::vector<char> bytes;
};

std::optional<Message> poll() {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  int size = 0;
  MPI_Get_count(&status, MPI_BYTE, &size);
  Message m{status.MPI_TAG, std::vector<char>(static_cast<std::size_t>(size))};
  MPI_Recv(m.bytes.data(), size, MPI_BYTE, 0, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return m;
}

void sendToCoordinator(int tag, const std::vector<char>& bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, tag, MPI_COMM_WORLD);
}

// Threads for this rank: its share of the node's cores among the evaluators
// there, and no more than the cores it is bound to (one, under srun
// --cpus-per-task=1; a socket's, under mpirun's default binding).
int defaultThreads(const Session& session) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int share = std::max(1, cores / std::max(1, session.evaluatorsOnNode()));
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) share = std::min(share, std::max(1, CPU_COUNT(&set)));
  return share;
}

struct Loaded {
  EvolveConfig config;
  std::unique_ptr<TrainingSet> training;
};

Loaded load(const ConfigMessage& message) {
  Loaded out{configFromJson(message.configJson), nullptr};
  if (message.instanceHashes.size() != out.config.instances.size())
    throw std::runtime_error("the configuration names " + std::to_string(out.config.instances.size()) +
                             " instances but carries " + std::to_string(message.instanceHashes.size()) + " hashes");
  for (std::size_t i = 0; i < out.config.instances.size(); ++i)
    if (fileHash(out.config.instances[i].path) != message.instanceHashes[i])
      throw std::runtime_error(out.config.instances[i].path + " differs from rank 0's file of that name");
  out.training = std::make_unique<TrainingSet>(out.config.instances, out.config.seeds);
  return out;
}

}  // namespace

int runEvaluatorRank(Session& session) {
  // The configuration, or the end (rank 0 ran another command, or failed).
  std::optional<Message> first;
  while (!(first = poll())) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  if (first->tag != kConfig) return 0;
  const ConfigMessage message = decodeConfig(first->bytes);
  Loaded loaded;
  ReadyMessage ready{0, session.host(), ""};
  try {
    loaded = load(message);
    ready.threads = message.threads > 0 ? message.threads : defaultThreads(session);
  } catch (const std::exception& e) {
    ready.error = e.what();
  }
  sendToCoordinator(kReady, encode(ready));
  if (!ready.error.empty()) {
    // Rank 0 reports it and goes on without this rank; a non-zero exit would
    // make mpirun end the whole job.
    while (!poll()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return 0;
  }

  LocalRunner runner(*loaded.training, loaded.config.budget, loaded.config.backend, ready.threads);
  std::deque<EvaluationTask> tasks;
  const auto heartbeat = std::chrono::duration<double>(message.heartbeatSeconds);
  const auto timeout = std::chrono::duration<double>(message.timeoutSeconds);
  auto lastSent = Clock::now();
  auto lastHeard = Clock::now();
  const auto next = [&]() -> std::optional<EvaluationTask> {
    if (tasks.empty()) return std::nullopt;
    EvaluationTask t = std::move(tasks.front());
    tasks.pop_front();
    return t;
  };
  for (;;) {
    bool received = false;
    while (auto m = poll()) {
      received = true;
      lastHeard = Clock::now();
      if (m->tag == kShutdown) return 0;  // the runner finishes the runs under way; rank 0 no longer wants them
      if (m->tag != kTask) continue;
      TaskMessage t = decodeTask(m->bytes);
      auto source = t.hasSource ? std::make_shared<const CandidateSource>(std::move(t.source)) : nullptr;
      tasks.push_back({t.candidate, t.job, t.programHash, std::move(source)});
    }
    const RunnerStep step = runner.step(next, std::chrono::milliseconds(20));
    for (const auto& result : step.finished) sendToCoordinator(kResult, encode(result));
    if (!step.finished.empty()) lastSent = Clock::now();
    if (Clock::now() - lastSent > heartbeat) {
      sendToCoordinator(kHeartbeat, {});
      lastSent = Clock::now();
    }
    if (session.threadMultiple() && Clock::now() - lastHeard > timeout) {
      std::fprintf(stderr, "rank %d: rank 0 sent nothing for %.0f s: ending\n", session.rank(), message.timeoutSeconds);
      return 1;
    }
    if (!received && step.finished.empty() && runner.inFlight() == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace ails::evolve::mpi

#include "evolve/mpi/Coordinator.h"

#include "evolve/mpi/Messages.h"
#include "solver/InputError.h"

#include <cstdio>

namespace ails::evolve::mpi {
namespace {

std::vector<char> receiveFrom(const MPI_Status& status) {
  int size = 0;
  MPI_Get_count(&status, MPI_BYTE, &size);
  std::vector<char> bytes(static_cast<std::size_t>(size));
  MPI_Recv(bytes.data(), size, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

}  // namespace

Coordinator::Coordinator(Session& session, const EvolveConfig& config, const CoordinatorOptions& options)
    : session_(session),
      options_(options),
      evaluators_(static_cast<std::size_t>(session.size() - 1)),
      aliveForBeats_(static_cast<std::size_t>(session.size() - 1)) {
  session_.markEvaluatorsUsed();
  ConfigMessage message{
      toJson(config), {}, options.threadsPerEvaluator, options.heartbeatSeconds, options.timeoutSeconds};
  for (const auto& instance : config.instances) message.instanceHashes.push_back(fileHash(instance.path));
  const std::vector<char> bytes = encode(message);
  for (int r = 1; r < session.size(); ++r) {
    evaluators_[r - 1].rank = r;
    send(r, kConfig, bytes);
  }
  // Every evaluator answers once it has read the instances.
  std::string refusals;
  int answered = 0;
  const auto deadline = Clock::now() + std::chrono::duration<double>(options.timeoutSeconds);
  while (answered < session.size() - 1 && Clock::now() < deadline) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kReady, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    const ReadyMessage ready = decodeReady(receiveFrom(status));
    Evaluator& e = evaluators_[status.MPI_SOURCE - 1];
    ++answered;
    e.host = ready.host;
    if (!ready.error.empty()) {
      refusals += "\n  rank " + std::to_string(e.rank) + " (" + ready.host + "): " + ready.error;
      continue;
    }
    e.threads = ready.threads;
    e.alive = true;
    e.lastHeard = Clock::now();
    aliveForBeats_[e.rank - 1] = true;
    ++stats_.evaluators;
    stats_.threads += e.threads;
  }
  for (auto& e : evaluators_)
    if (!e.alive && e.host.empty()) refusals += "\n  rank " + std::to_string(e.rank) + ": no answer in time";
  if (stats_.evaluators == 0) {
    session_.shutdownEvaluators();
    throw solver::InputError("no MPI evaluator rank could start:" + refusals);
  }
  if (!refusals.empty())
    std::fprintf(stderr, "warning: %d of %d evaluator ranks could not start:%s\n",
                 session.size() - 1 - stats_.evaluators, session.size() - 1, refusals.c_str());
  // Evaluators that hear nothing for the timeout end; the heartbeats keep
  // them waiting while rank 0 is busy elsewhere (generating, screening).
  if (session_.threadMultiple()) heartbeats_ = std::thread([this] { beat(); });
}

Coordinator::~Coordinator() {
  closing_ = true;
  if (heartbeats_.joinable()) heartbeats_.join();
  session_.shutdownEvaluators();
}

void Coordinator::beat() {
  const auto interval = std::chrono::duration<double>(options_.heartbeatSeconds);
  auto nextBeat = Clock::now();
  while (!closing_) {
    if (Clock::now() >= nextBeat) {
      for (std::size_t i = 0; i < aliveForBeats_.size(); ++i) {
        if (!aliveForBeats_[i]) continue;
        MPI_Request request;
        MPI_Isend(nullptr, 0, MPI_BYTE, static_cast<int>(i) + 1, kHeartbeat, MPI_COMM_WORLD, &request);
        MPI_Request_free(&request);
      }
      nextBeat = Clock::now() + std::chrono::duration_cast<Clock::duration>(interval);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

int Coordinator::inFlight() const {
  int n = 0;
  for (const auto& e : evaluators_)
    if (e.alive) n += static_cast<int>(e.running.size());
  return n;
}

void Coordinator::send(int rank, int tag, std::vector<char> bytes) {
  sends_.push_back({std::move(bytes), MPI_REQUEST_NULL});
  PendingSend& s = sends_.back();
  MPI_Isend(s.bytes.data(), static_cast<int>(s.bytes.size()), MPI_BYTE, rank, tag, MPI_COMM_WORLD, &s.request);
}

void Coordinator::completeSends() {
  for (auto it = sends_.begin(); it != sends_.end();) {
    int done = 0;
    MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
    it = done ? sends_.erase(it) : std::next(it);
  }
}

void Coordinator::receive(RunnerStep& out) {
  const double start = threadCpuSeconds();
  bool any = false;
  for (;;) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) break;
    any = true;
    const std::vector<char> bytes = receiveFrom(status);
    if (status.MPI_SOURCE < 1 || status.MPI_SOURCE >= session_.size()) continue;
    Evaluator& e = evaluators_[status.MPI_SOURCE - 1];
    if (!e.alive) continue;  // lost: its runs were handed to others
    e.lastHeard = Clock::now();
    if (status.MPI_TAG != kResult) continue;
    TaskResult result = decodeResult(bytes);
    ++stats_.results;
    stats_.resultBytes += static_cast<long long>(bytes.size());
    for (auto it = e.running.begin(); it != e.running.end(); ++it)
      if (it->candidate == result.candidate && it->job == result.job) {
        e.running.erase(it);
        out.finished.push_back(std::move(result));
        break;
      }
  }
  (any ? stats_.receiveCpuSeconds : stats_.idleCpuSeconds) += threadCpuSeconds() - start;
}

void Coordinator::lose(Evaluator& e, const std::string& why, RunnerStep* out) {
  session_.markRankLost();
  e.alive = false;
  aliveForBeats_[e.rank - 1] = false;
  ++stats_.lostEvaluators;
  stats_.threads -= e.threads;
  stats_.lostRuns += static_cast<long long>(e.running.size());
  std::fprintf(stderr, "\nwarning: MPI rank %d (%s) %s: its %zu runs under way go to other ranks\n", e.rank,
               e.host.c_str(), why.c_str(), e.running.size());
  if (out) out->lost.insert(out->lost.end(), e.running.begin(), e.running.end());
  e.running.clear();
  // If it was only stopped, it ends when it wakes; what it sends is dropped.
  send(e.rank, kShutdown, {});
}

void Coordinator::dropSilent(RunnerStep& out) {
  const auto now = Clock::now();
  const auto timeout = std::chrono::duration<double>(options_.timeoutSeconds);
  for (auto& e : evaluators_)
    if (e.alive && now - e.lastHeard > timeout) {
      char why[96];
      std::snprintf(why, sizeof why, "sent nothing for %.0f s", options_.timeoutSeconds);
      lose(e, why, &out);
    }
  if (stats_.threads <= 0)
    throw solver::InputError(
        "every MPI evaluator rank is lost; the archive keeps every finished run: continue with `ails evolve --resume`");
}

RunnerStep Coordinator::step(const TaskSource& next, std::chrono::milliseconds wait) {
  RunnerStep out;
  receive(out);
  dropSilent(out);
  // Fill free slots, one rank at a time in turn, so that no rank waits while another has two.
  const double dispatchStart = threadCpuSeconds();
  bool more = true;
  while (more) {
    more = false;
    for (std::size_t k = 0; k < evaluators_.size(); ++k) {
      Evaluator& e = evaluators_[(nextRank_ + k) % evaluators_.size()];
      if (!e.alive || static_cast<int>(e.running.size()) >= e.threads) continue;
      std::optional<EvaluationTask> task = next();
      if (!task) {
        more = false;
        break;
      }
      TaskMessage message{task->candidate, task->job, task->programHash, false, {}};
      if (e.programsSent.insert(task->programHash).second) {
        message.hasSource = true;
        message.source = *task->source;
      }
      std::vector<char> bytes = encode(message);
      ++stats_.tasks;
      stats_.taskBytes += static_cast<long long>(bytes.size());
      if (message.hasSource) {
        ++stats_.sourcesSent;
        stats_.sourceBytes += static_cast<long long>(bytes.size());
      }
      send(e.rank, kTask, std::move(bytes));
      e.running.push_back(std::move(*task));
      more = true;
    }
    nextRank_ = (nextRank_ + 1) % evaluators_.size();
  }
  stats_.dispatchCpuSeconds += threadCpuSeconds() - dispatchStart;
  // Wait for a result, polling: a blocking receive would spin a core that
  // the evaluators on this node need.
  const auto deadline = Clock::now() + wait;
  while (out.finished.empty() && out.lost.empty() && inFlight() > 0 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    receive(out);
  }
  completeSends();
  return out;
}

}  // namespace ails::evolve::mpi

#include "evolve/Evolution.h"

#include "dsl/Formatter.h"
#include "evolve/ContentHash.h"
#include "evolve/LocalRunner.h"
#include "evolve/Probe.h"
#include "evolve/ProgramCache.h"
#include "evolve/RunQueue.h"
#include "loader/ProgramLoader.h"
#include "solver/InputError.h"
#include "solver/Random.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

namespace ails::evolve {
namespace {

// One stream per (run, generation, slot, purpose), independent of the order
// in which work happens.
std::uint64_t streamSeed(std::uint64_t run, int generation, int slot, int purpose) {
  std::uint64_t x = run * 0x9E3779B97F4A7C15ULL;
  for (std::uint64_t part : {static_cast<std::uint64_t>(generation), static_cast<std::uint64_t>(slot),
                             static_cast<std::uint64_t>(purpose)}) {
    x ^= part + 0x9E3779B97F4A7C15ULL + (x << 6) + (x >> 2);
    x = (x ^ (x >> 31)) * 0xBF58476D1CE4E5B9ULL;
  }
  return x;
}

enum Purpose { kGenerate = 0, kParents = 1, kAudit = 2, kEarlyStop = 3, kDiversity = 4 };

// Runs `work(i)` for i in [0, count) on `threads` threads; the first
// exception stops the hand-out of work and is rethrown after all have ended.
template <class Work>
void parallelFor(int count, int threads, Work work) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, std::min(threads, count)); ++t)
    pool.emplace_back([&] {
      for (int i = next++; i < count; i = next++) {
        try {
          work(i);
        } catch (...) {
          std::lock_guard lock(failureMutex);
          if (!failure) failure = std::current_exception();
          next = count;
        }
      }
    });
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

std::uint64_t earlyStopSeed(std::uint64_t runSeed, int generation, int slot) {
  return streamSeed(runSeed, generation, slot, kEarlyStop);
}

std::string identityOf(const dsl::CheckedProgram& program) { return dsl::format(program.program, "h"); }

Evolution::Evolution(Archive& archive, EvolveConfig config, Generator& generator, Prescreener* prescreener, int workers,
                     RunnerFactory runnerFactory)
    : archive_(archive),
      config_(std::move(config)),
      generator_(generator),
      prescreener_(prescreener),
      workers_(std::max(1, workers)),
      runnerFactory_(std::move(runnerFactory)) {}

Evolution::~Evolution() = default;

std::vector<Evolution::Member> Evolution::loadPopulation(int generation) {
  std::vector<Member> members;
  const auto ids = archive_.population(generation);
  if (!ids) return members;
  std::map<long long, CandidateRecord> byId;
  for (auto& c : archive_.candidates()) byId[c.id] = c;
  for (long long id : *ids) {
    const CandidateRecord& r = byId.at(id);
    members.push_back({r, loader::checkSource(r.source, "candidate-" + std::to_string(id) + ".rh")});
  }
  return members;
}

GenerationRequest Evolution::request(int generation, int slot, const std::vector<Member>& population) const {
  GenerationRequest r;
  r.generation = generation;
  r.slot = slot;
  r.seed = streamSeed(config_.seed, generation, slot, kGenerate);
  const int perOperator = config_.offspringPerGeneration() / static_cast<int>(config_.operators.size());
  r.op = generation == 0 ? Operator::O1 : *parseOperator(config_.operators[slot / perOperator]);
  if (population.empty()) return r;

  // Fitness-proportional (to 1/gap) or EoH's rank weights, without replacement.
  std::vector<double> weights;
  for (std::size_t i = 0; i < population.size(); ++i) {
    const double f = population[i].record.fitness.value_or(1e9);
    weights.push_back(config_.parentSelection == "rank" ? 1.0 / static_cast<double>(i + population.size())
                                                        : 1.0 / std::max(f, 1e-3));
  }
  solver::Random random(streamSeed(config_.seed, generation, slot, kParents));
  const int wanted =
      std::min<int>(usesSeveralParents(r.op) ? config_.parentsShown : 1, static_cast<int>(population.size()));
  for (int k = 0; k < wanted; ++k) {
    double total = 0;
    for (double w : weights) total += w;
    double u = random.uniform() * total;
    std::size_t pick = 0;
    while (pick + 1 < weights.size() && (u -= weights[pick]) >= 0) ++pick;
    while (weights[pick] == 0 && pick + 1 < weights.size()) ++pick;
    const Member& m = population[pick];
    r.parents.push_back({m.record.id, m.program, m.record.description, m.record.fitness});
    weights[pick] = 0;
  }
  return r;
}

void Evolution::produce(int generation, const std::vector<Member>& population) {
  const int seeds = generation == 0 ? static_cast<int>(config_.seedSources.size()) : 0;
  const int slots = generation == 0 ? std::max(config_.populationSize, seeds) : config_.offspringPerGeneration();
  for (int s = 0; s < seeds; ++s) {
    if (archive_.candidate(0, s)) continue;
    CandidateRecord r;
    r.generation = 0;
    r.slot = s;
    r.op = "seed";
    r.source = config_.seedSources[s];
    r.description = "seed heuristic " + config_.seedNames[s];
    r.status = CandidateStatus::Generated;
    archive_.insertCandidate(r);
  }
  std::vector<int> missing;
  for (int s = seeds; s < slots; ++s)
    if (!archive_.candidate(generation, s)) missing.push_back(s);
  // Generation 0's O1 prompts show the seeds as the parents.
  std::vector<Member> seedMembers;
  if (generation == 0)
    for (int s = 0; s < seeds; ++s) {
      const CandidateRecord r = *archive_.candidate(0, s);
      seedMembers.push_back({r, loader::checkSource(r.source, "seed.rh")});
    }
  const std::vector<Member>& parents = generation == 0 ? seedMembers : population;
  // Generated in parallel, stored in slot order, so that ids do not depend on timing.
  std::vector<CandidateRecord> made(missing.size());
  parallelFor(static_cast<int>(missing.size()), generator_.concurrency(), [&](int i) {
    if (stop_) return;
    const GenerationRequest req = request(generation, missing[i], parents);
    const GeneratedCandidate out = generator_.generate(req);
    CandidateRecord& r = made[i];
    r.generation = generation;
    r.slot = missing[i];
    r.op = operatorName(req.op);
    for (const auto& p : req.parents)
      if (generation > 0) r.parents.push_back(p.id);
    r.source = out.source;
    r.description = out.description;
    r.diagnostics = out.diagnostics;
    r.attempts = out.attempts;
    r.status = out.source.empty() ? CandidateStatus::Invalid : CandidateStatus::Generated;
  });
  if (stop_) return;
  for (const auto& r : made) archive_.insertCandidate(r);
}

void Evolution::screen(int generation, const std::vector<Member>& population) {
  std::vector<CandidateRecord> all = archive_.candidates();
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
    return std::tie(a.generation, a.slot) < std::tie(b.generation, b.slot);
  });
  std::map<std::string, long long> identities;
  std::map<std::string, long long> signatures;
  for (CandidateRecord& c : all) {
    if (c.status == CandidateStatus::Invalid) continue;
    if (c.status == CandidateStatus::Generated) {
      if (stop_) return;
      auto program = loader::checkSource(c.source, "candidate-" + std::to_string(c.id) + ".rh");
      c.identity = identityOf(*program);
      ProbeResult probe = probes_->run(program, config_.budget.fuel, config_.backend);
      c.probe = probe.signature;
      if (auto it = identities.find(c.identity); it != identities.end()) {
        c.status = CandidateStatus::Duplicate;
        c.duplicateOf = it->second;
        c.diagnostics = "the same canonical form as #" + std::to_string(it->second);
      } else if (!probe.fault.empty()) {
        c.status = CandidateStatus::Faulty;
        c.diagnostics = "on a probe state: " + probe.fault;
      } else if (auto sig = signatures.find(c.probe); sig != signatures.end()) {
        c.status = CandidateStatus::Duplicate;
        c.duplicateOf = sig->second;
        c.diagnostics = "the same selections on every probe state as #" + std::to_string(sig->second);
      } else {
        c.status = CandidateStatus::Pending;
        if (prescreener_ && config_.prescreenVotes > 0 && !population.empty() && generation > 0) {
          const Member& worst = population.back();
          const GenerationRequest req = request(generation, c.slot, population);
          const int yes = prescreener_->votesFor(
              req, c.source, {worst.record.id, worst.program, worst.record.description, worst.record.fitness},
              config_.prescreenVotes);
          PrescreenRecord vote{c.id, yes, config_.prescreenVotes, 2 * yes > config_.prescreenVotes, false};
          if (!vote.evaluate) {
            solver::Random audit(streamSeed(config_.seed, generation, c.slot, kAudit));
            vote.audited = audit.uniform() < config_.prescreenAudit;
            if (!vote.audited) {
              c.status = CandidateStatus::Rejected;
              c.diagnostics = "the pre-screen vote: " + std::to_string(yes) + " of " +
                              std::to_string(config_.prescreenVotes) + " expect it to beat the worst member";
            }
          }
          archive_.recordPrescreen(vote);
        }
      }
      archive_.updateCandidate(c);
    }
    if (c.status == CandidateStatus::Invalid || c.identity.empty()) continue;
    identities.emplace(c.identity, c.id);
    if (c.status != CandidateStatus::Faulty && c.status != CandidateStatus::Duplicate && !c.probe.empty())
      signatures.emplace(c.probe, c.id);
  }
}

Trajectories Evolution::earlierTrajectories(int generation) const {
  Trajectories out;
  const std::size_t first = config_.seeds.size();
  for (const auto& c : archive_.candidates()) {
    if (c.generation >= generation || c.status == CandidateStatus::Duplicate) continue;
    const auto runs = archive_.evaluations(c.id);
    if (runs.size() < first) continue;
    std::vector<const JobResult*> head;
    for (std::size_t k = 0; k < first; ++k)
      if (!runs[k].result.faulted()) head.push_back(&runs[k].result);
    if (head.size() == first) out.emplace(trajectoryKey(head), c.id);
  }
  return out;
}

void Evolution::evaluate(int generation, const std::vector<Member>& population, const EvolutionHooks& hooks) {
  const Member* worst = population.empty() ? nullptr : &population.back();
  const std::optional<double> worstFitness = worst ? worst->record.fitness : std::nullopt;
  const std::vector<EvaluationRecord> worstRuns =
      worst ? archive_.evaluations(worst->record.id) : std::vector<EvaluationRecord>{};
  const Trajectories earlier = earlierTrajectories(generation);
  const JudgeContext context{config_, static_cast<int>(training_->jobs().size()), worst ? &worst->record : nullptr,
                             worstRuns, earlier};
  RunQueue queue(*training_);
  int done = 0;
  int pending = 0;
  for (CandidateRecord& c : archive_.candidates()) {
    if (c.generation != generation) continue;
    if (c.status != CandidateStatus::Pending) {
      ++done;
      continue;
    }
    CandidateJudge judge(c, context, earlyStopSeed(config_.seed, c.generation, c.slot));
    for (const auto& run : archive_.evaluations(c.id)) judge.add(run);
    if (judge.settled()) {  // killed between its last run and its verdict
      archive_.settleCandidate(judge.record(), judge.used());
      ++done;
      continue;
    }
    auto source =
        std::make_shared<const CandidateSource>(CandidateSource{"candidate-" + std::to_string(c.id) + ".rh", c.source});
    std::uint64_t hash = 0;
    try {
      hash = contentHash(loader::checkSource(source->text, source->fileName)->canonical);
    } catch (const std::exception& e) {
      c.status = CandidateStatus::Faulty;
      c.diagnostics = e.what();
      archive_.updateCandidate(c);
      ++done;
      continue;
    }
    queue.add(std::move(judge), hash, std::move(source));
    ++pending;
  }
  int settled = 0;
  const double cpuStart = threadCpuSeconds();
  const auto next = [&]() -> std::optional<EvaluationTask> {
    if (stop_) return std::nullopt;
    return queue.next();
  };
  auto lastReport = std::chrono::steady_clock::now() - std::chrono::hours(1);
  while ((settled < pending && !stop_) || runner_->inFlight() > 0) {
    RunnerStep step = runner_->step(next, std::chrono::milliseconds(100));
    const double handlingStart = threadCpuSeconds();
    for (const auto& lost : step.lost) queue.handBack(lost);
    for (const auto& finished : step.finished) {
      ++stats_.runsMade;
      CandidateJudge* judge = queue.judge(finished.candidate);
      if (!judge || judge->settled() || judge->has(finished.job)) {
        ++stats_.runsNotNeeded;
        stats_.notNeededCpuSeconds += finished.result.cpuSeconds;
        continue;
      }
      const Job& job = training_->jobs()[finished.job];
      const EvaluationRecord run{finished.candidate, finished.job, training_->describe(job.instance).name, job.seed,
                                 finished.result};
      archive_.insertEvaluation(run);
      judge->add(run);
      if (judge->settled()) {
        stats_.runsNotNeeded += judge->unused();
        stats_.notNeededCpuSeconds += judge->unusedCpuSeconds();
        // Runs made ahead of the verdict and not used leave the archive, so
        // that it holds what a one-thread run would.
        archive_.settleCandidate(judge->record(), judge->used());
        ++settled;
      }
    }
    stats_.resultCpuSeconds += threadCpuSeconds() - handlingStart;
    if (step.finished.empty() && step.lost.empty() && runner_->inFlight() == 0 && settled < pending && !stop_)
      throw std::logic_error("evaluation stalled: no run to hand out and none under way");
    const auto now = std::chrono::steady_clock::now();
    if (now - lastReport >= std::chrono::seconds(1)) {
      report(hooks, generation, done + settled, pending - settled, worstFitness);
      lastReport = now;
    }
  }
  stats_.loopCpuSeconds += threadCpuSeconds() - cpuStart;
  report(hooks, generation, done + settled, pending - settled, worstFitness);
}

std::vector<long long> Evolution::updatePopulation(int generation, const std::vector<Member>& previous) {
  std::vector<std::pair<double, long long>> pool;
  for (const auto& m : previous) pool.push_back({*m.record.fitness, m.record.id});
  for (const auto& c : archive_.candidates())
    if (c.generation == generation && c.status == CandidateStatus::Evaluated) pool.push_back({*c.fitness, c.id});
  std::sort(pool.begin(), pool.end());
  // EoH's diversity rule: one member per fitness value.
  std::vector<long long> distinct;
  double last = std::nan("");
  for (const auto& [f, id] : pool) {
    if (!distinct.empty() && std::abs(f - last) < 1e-9) continue;
    distinct.push_back(id);
    last = f;
  }
  const int size = config_.populationSize;
  const int elite = std::max(1, size - config_.diversitySlots);
  std::vector<long long> members(distinct.begin(),
                                 distinct.begin() + std::min<int>(elite, static_cast<int>(distinct.size())));
  std::vector<long long> rest(distinct.begin() + static_cast<long>(members.size()), distinct.end());
  // The paper keeps some weaker heuristics for diversity: the last places go to random non-elite ones.
  solver::Random random(streamSeed(config_.seed, generation, 0, kDiversity));
  while (static_cast<int>(members.size()) < size && !rest.empty()) {
    const int pick = random.below(static_cast<int>(rest.size()));
    members.push_back(rest[pick]);
    rest.erase(rest.begin() + pick);
  }
  std::map<long long, double> fitness;
  for (const auto& [f, id] : pool) fitness[id] = f;
  std::stable_sort(members.begin(), members.end(), [&](long long a, long long b) { return fitness[a] < fitness[b]; });
  archive_.savePopulation(generation, members);
  return members;
}

void Evolution::report(const EvolutionHooks& hooks, int generation, int done, int queued, std::optional<double> worst) {
  if (!hooks.progress) return;
  const ArchiveTotals totals = archive_.totals();
  EvolutionProgress p;
  p.generation = generation;
  p.generations = config_.generations;
  p.done = done;
  p.queued = queued;
  p.totalCandidates = totals.candidates;
  p.best = totals.bestFitness;
  p.worst = worst;
  p.cpuSeconds = totals.cpuSeconds;
  p.tokens = hooks.tokens ? hooks.tokens() : 0;
  const int total = std::max(config_.populationSize, static_cast<int>(config_.seedSources.size())) +
                    config_.generations * config_.offspringPerGeneration();
  if (totals.settled > 0)
    p.secondsLeft = p.cpuSeconds / totals.settled * std::max(0, total - totals.settled) / runner_->slots();
  hooks.progress(p);
}

void Evolution::run(const EvolutionHooks& hooks) {
  if (config_.instances.empty()) throw solver::InputError("no training instances");
  training_ = std::make_unique<TrainingSet>(config_.instances, config_.seeds);
  probes_ = std::make_unique<ProbeSet>(training_->instance(0));
  runner_ = runnerFactory_ ? runnerFactory_(*training_, config_)
                           : std::make_unique<LocalRunner>(*training_, config_.budget, config_.backend, workers_);
  for (int g = 0; g <= config_.generations && !stop_; ++g) {
    if (archive_.population(g)) continue;
    const std::vector<Member> previous = g == 0 ? std::vector<Member>{} : loadPopulation(g - 1);
    produce(g, previous);
    screen(g, previous);
    evaluate(g, previous, hooks);
    if (stop_) break;
    updatePopulation(g, previous);
  }
}

}  // namespace ails::evolve

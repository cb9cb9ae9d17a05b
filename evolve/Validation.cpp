#include "evolve/Validation.h"

#include "loader/ProgramLoader.h"
#include "solver/Ails.h"
#include "solver/InputError.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <map>
#include <thread>
#include <tuple>

namespace ails::evolve {
using nlohmann::json;

namespace {

using RunKey = std::tuple<long long, std::string, std::uint64_t, long long>;

struct Block {
  int instance;
  std::uint64_t seed;
};

// Seed-major, so that the first tests have seen every instance.
std::vector<Block> blocksOf(const ValidationOptions& o) {
  std::vector<Block> blocks;
  for (std::uint64_t seed : o.seeds)
    for (int i = 0; i < static_cast<int>(o.instances.size()); ++i) blocks.push_back({i, seed});
  return blocks;
}

}  // namespace

bool ValidationSummary::beatsEverySeed() const {
  if (againstSeeds.empty() || best == 0) return false;
  for (const auto& s : againstSeeds)
    if (!(s.comparison.interval.high < 0 && s.comparison.wilcoxon.pValue < alpha)) return false;
  return true;
}

ValidationSummary validate(Archive& archive, const ValidationOptions& o, const ValidationProgress& progress) {
  if (o.instances.empty() || o.seeds.empty()) throw solver::InputError("validation: no instances or no seeds");
  std::vector<CandidateRecord> contenders, seeds;
  for (auto& c : archive.candidates()) {
    if (c.status != CandidateStatus::Evaluated || !c.fitness) continue;
    (c.op == "seed" ? seeds : contenders).push_back(c);
  }
  std::stable_sort(contenders.begin(), contenders.end(),
                   [](const auto& a, const auto& b) { return *a.fitness < *b.fitness; });
  if (static_cast<int>(contenders.size()) > o.top) contenders.resize(o.top);
  if (contenders.empty()) throw solver::InputError(archive.path() + ": no evaluated candidate to validate");

  std::map<long long, CandidateRecord> byId;
  std::map<long long, std::shared_ptr<const dsl::CheckedProgram>> programs;
  std::vector<long long> contenderIds, seedIds;
  for (auto* group : {&contenders, &seeds})
    for (const auto& c : *group) {
      byId[c.id] = c;
      programs[c.id] = loader::checkSource(c.source, "candidate-" + std::to_string(c.id) + ".rh");
      (group == &contenders ? contenderIds : seedIds).push_back(c.id);
    }

  const TrainingSet instances(o.instances, {});
  std::map<RunKey, ValidationRunRecord> done;
  for (auto& r : archive.validationRuns()) done[{r.candidate, r.instance, r.seed, r.iterations}] = r;
  const std::vector<Block> blocks = blocksOf(o);
  Race race(contenderIds, seedIds, o.alpha, o.firstTest > 0 ? o.firstTest : static_cast<int>(o.instances.size()));
  double cpu = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Block& block = blocks[b];
    const TrainingInstance& described = instances.describe(block.instance);
    const long long iterations =
        solver::scaledIterations(o.iterationsPerCustomer, instances.instance(block.instance).numCustomers());
    const std::vector<long long> running = race.running();
    if (progress) progress(static_cast<int>(b), static_cast<int>(blocks.size()), running);
    std::vector<ValidationRunRecord> results(running.size());
    std::atomic<std::size_t> next{0};  // each index is one thread's: results[k] needs no lock
    auto work = [&] {
      for (std::size_t k; (k = next.fetch_add(1)) < running.size();) {
        const RunKey key{running[k], described.name, block.seed, iterations};
        if (auto it = done.find(key); it != done.end()) {
          results[k] = it->second;
          continue;
        }
        const JobResult r =
            instances.run(programs.at(running[k]), {block.instance, block.seed}, {iterations, 0, o.fuel}, o.backend);
        std::string error;
        if (r.faulted()) error = !r.error.empty() ? r.error : "faulted: " + r.lastFault;
        const ValidationRunRecord record{running[k], described.name, block.seed,   iterations, r.cost,
                                         r.gap,      r.seconds,      r.cpuSeconds, error};
        archive.insertValidationRun(record);
        results[k] = record;
      }
    };
    std::vector<std::thread> threads;
    for (int w = 0; w < std::min<int>(o.workers, static_cast<int>(running.size())); ++w) threads.emplace_back(work);
    for (auto& t : threads) t.join();
    std::map<long long, double> gaps;
    for (const auto& r : results) {
      // A fault in validation counts as the worst result of the block, so that the candidate loses it.
      gaps[r.candidate] = r.error.empty() ? r.gap : 100.0;
      cpu += r.cpuSeconds;
    }
    race.addBlock(gaps);
  }

  ValidationSummary s;
  for (const auto& i : o.instances) s.instances.push_back(i.name);
  s.seeds = o.seeds;
  s.iterationsPerCustomer = o.iterationsPerCustomer;
  s.alpha = o.alpha;
  s.blocks = race.blocks();
  s.cpuSeconds = cpu;
  for (const auto& e : race.entrants()) {
    ValidatedCandidate v{
        e.id, byId.at(e.id).op, e.reference, byId.at(e.id).fitness, 0, static_cast<int>(e.gaps.size()), e.leftAfter};
    for (double g : e.gaps) v.meanGap += g / static_cast<double>(e.gaps.size());
    s.candidates.push_back(v);
  }
  std::stable_sort(s.candidates.begin(), s.candidates.end(), [](const auto& a, const auto& b) {
    if ((a.leftAfter == 0) != (b.leftAfter == 0)) return a.leftAfter == 0;
    return a.meanGap < b.meanGap;
  });
  s.best = race.bestContender();
  const auto gapsOf = [&](long long id) {
    for (const auto& e : race.entrants())
      if (e.id == id) return e.gaps;
    return std::vector<double>{};
  };
  if (s.best != 0)
    for (long long seed : seedIds) s.againstSeeds.push_back({seed, stats::comparePaired(gapsOf(seed), gapsOf(s.best))});
  archive.setMeta("validation", toJson(s));
  return s;
}

std::string toJson(const ValidationSummary& s) {
  json candidates = json::array(), against = json::array();
  for (const auto& c : s.candidates)
    candidates.push_back({{"id", c.id},
                          {"op", c.op},
                          {"seed", c.seed},
                          {"training_fitness", c.trainingFitness ? json(*c.trainingFitness) : json(nullptr)},
                          {"mean_gap", c.meanGap},
                          {"blocks", c.blocks},
                          {"left_after", c.leftAfter}});
  for (const auto& a : s.againstSeeds) {
    const auto& c = a.comparison;
    against.push_back({{"seed", a.seed},
                       {"pairs", c.pairs},
                       {"mean_difference", c.meanDifference},
                       {"low", c.interval.low},
                       {"high", c.interval.high},
                       {"wins", c.wins},
                       {"ties", c.ties},
                       {"losses", c.losses},
                       {"p", c.wilcoxon.pValue}});
  }
  return json{
      {"instances", s.instances}, {"seeds", s.seeds},         {"iterations_per_customer", s.iterationsPerCustomer},
      {"alpha", s.alpha},         {"blocks", s.blocks},       {"candidates", candidates},
      {"best", s.best},           {"against_seeds", against}, {"cpu_seconds", s.cpuSeconds}}
      .dump(2);
}

std::optional<ValidationSummary> storedValidation(const Archive& archive) {
  const std::optional<std::string> text = archive.meta("validation");
  if (!text) return std::nullopt;
  try {
    const json j = json::parse(*text);
    ValidationSummary s;
    s.instances = j.at("instances").get<std::vector<std::string>>();
    s.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
    s.iterationsPerCustomer = j.at("iterations_per_customer");
    s.alpha = j.at("alpha");
    s.blocks = j.at("blocks");
    for (const auto& c : j.at("candidates")) {
      ValidatedCandidate v{c.at("id"),       c.at("op"),     c.at("seed"),      std::nullopt,
                           c.at("mean_gap"), c.at("blocks"), c.at("left_after")};
      if (!c.at("training_fitness").is_null()) v.trainingFitness = c.at("training_fitness").get<double>();
      s.candidates.push_back(v);
    }
    s.best = j.at("best");
    for (const auto& a : j.at("against_seeds")) {
      SeedComparison sc;
      sc.seed = a.at("seed");
      sc.comparison.pairs = a.at("pairs");
      sc.comparison.meanDifference = a.at("mean_difference");
      sc.comparison.interval = {a.at("low"), a.at("high")};
      sc.comparison.wins = a.at("wins");
      sc.comparison.ties = a.at("ties");
      sc.comparison.losses = a.at("losses");
      sc.comparison.wilcoxon.pValue = a.at("p");
      s.againstSeeds.push_back(sc);
    }
    s.cpuSeconds = j.at("cpu_seconds");
    return s;
  } catch (const json::exception& e) {
    throw solver::InputError(archive.path() + ": the stored validation is unreadable: " + e.what());
  }
}

}  // namespace ails::evolve

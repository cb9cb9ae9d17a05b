#pragma once
// The validation stage of an evolution run (`ails evolve validate`, and at
// the end of a run): the top candidates by training fitness and the seed
// heuristics re-run at a higher fidelity on instances the training never saw,
// an iteration budget scaled to each instance's size, in a race (Race.h) so
// that the runs go to the contenders. The runs are stored in the archive as
// they finish (a killed validation resumes from them), and the summary with
// them; the best contender is compared with each seed over all blocks.

#include "evolve/Archive.h"
#include "evolve/Evaluator.h"
#include "evolve/Race.h"
#include "loader/Backend.h"
#include "stats/PairedComparison.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ails::evolve {

struct ValidationOptions {
  std::vector<TrainingInstance> instances;
  std::vector<std::uint64_t> seeds{1, 2, 3, 4, 5};
  double iterationsPerCustomer = 10;  // a run's budget: this x n iterations
  int top = 5;                        // contenders: the best by training fitness
  double alpha = 0.05;
  int firstTest = 0;  // blocks before the first test; 0: one per instance (a pass with the first seed)
  loader::Backend backend = loader::Backend::Jit;
  std::int64_t fuel = 5'000'000;
  int workers = 1;
};

struct ValidatedCandidate {
  long long id = 0;
  std::string op;
  bool seed = false;
  std::optional<double> trainingFitness;
  double meanGap = 0;  // over the blocks it ran
  int blocks = 0;
  int leftAfter = 0;  // 0: it stayed in the race
};

struct SeedComparison {
  long long seed = 0;
  stats::PairedComparison comparison;  // the best contender - the seed, over every block
};

struct ValidationSummary {
  std::vector<std::string> instances;
  std::vector<std::uint64_t> seeds;
  double iterationsPerCustomer = 0;
  double alpha = 0;
  int blocks = 0;
  std::vector<ValidatedCandidate> candidates;  // by validated mean gap, those in the race first
  long long best = 0;                          // the best contender
  std::vector<SeedComparison> againstSeeds;
  double cpuSeconds = 0;
  // Whether the best contender is better than every seed with significance
  // (the interval of the paired difference below 0 and Wilcoxon p < alpha).
  bool beatsEverySeed() const;
};

using ValidationProgress = std::function<void(int block, int blocks, const std::vector<long long>& running)>;

// Throws InputError when the archive has no evaluated candidate or seed.
ValidationSummary validate(Archive& archive, const ValidationOptions& options, const ValidationProgress& progress = {});

std::string toJson(const ValidationSummary& summary);
std::optional<ValidationSummary> storedValidation(const Archive& archive);  // the last one saved

}  // namespace ails::evolve

// The validation stage on a bundled instance: who races, what it stores, and a second call that reuses the runs.

#include "evolve/Validation.h"

#include "evolve/EvolveConfig.h"
#include "evolve/SeedHeuristics.h"
#include "solver/InputError.h"
#include "tests/evolve/EvolveTestSupport.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace evolve;

long long addEvaluated(Archive& archive, int slot, const std::string& op, const std::string& source, double fitness) {
  CandidateRecord c;
  c.slot = slot;
  c.op = op;
  c.source = source;
  c.status = CandidateStatus::Evaluated;
  c.fitness = fitness;
  return archive.insertCandidate(c);
}

TEST(Validation, RacesTheTopCandidatesWithTheSeedsAndResumesFromTheStoredRuns) {
  EvolveConfig config;
  config.instances = {{"X-n101-k25", std::string(AILS_INSTANCES_DIR) + "/X-n101-k25.vrp", 27591}};
  Archive archive = Archive::create(freshPath("validation.sqlite"), toJson(config));
  const auto seeds = builtinSeeds();
  ASSERT_GE(seeds.size(), 3u);
  const long long seed = addEvaluated(archive, 0, "seed", seeds[0].text, 1.0);
  const long long best = addEvaluated(archive, 1, "O1", seeds[1].text, 0.5);
  addEvaluated(archive, 2, "O2", seeds[2].text, 0.7);  // third by training fitness: not among the top 1

  ValidationOptions o;
  o.instances = {{"X-n148-k46", std::string(AILS_INSTANCES_DIR) + "/X-n148-k46.vrp", 43448}};
  o.seeds = {1, 2};
  o.iterationsPerCustomer = 0.5;
  o.top = 1;
  o.workers = 2;
  o.backend = loader::Backend::Interpreter;
  const ValidationSummary summary = validate(archive, o);
  EXPECT_EQ(summary.blocks, 2);
  ASSERT_EQ(summary.candidates.size(), 2u);
  EXPECT_EQ(summary.best, best);
  ASSERT_EQ(summary.againstSeeds.size(), 1u);
  EXPECT_EQ(summary.againstSeeds[0].seed, seed);
  EXPECT_EQ(summary.againstSeeds[0].comparison.pairs, 2u);
  const auto runs = archive.validationRuns();
  ASSERT_EQ(runs.size(), 4u);
  for (const auto& r : runs) {
    EXPECT_EQ(r.iterations, 74);  // 0.5 x 147 customers, rounded
    EXPECT_TRUE(r.error.empty()) << r.error;
    EXPECT_GE(r.gap, 0);
  }

  const ValidationSummary again = validate(archive, o);
  EXPECT_EQ(archive.validationRuns().size(), 4u) << "the stored runs are reused, not made again";
  EXPECT_EQ(toJson(again), toJson(summary));
  ASSERT_TRUE(storedValidation(archive));
  EXPECT_EQ(toJson(*storedValidation(archive)), toJson(summary));
}

TEST(Validation, AnArchiveWithoutEvaluatedCandidatesIsAnInputError) {
  Archive archive = Archive::create(freshPath("validation-empty.sqlite"), toJson(EvolveConfig{}));
  ValidationOptions o;
  o.instances = {{"X-n148-k46", std::string(AILS_INSTANCES_DIR) + "/X-n148-k46.vrp", 43448}};
  EXPECT_THROW(validate(archive, o), solver::InputError);
}

}  // namespace
}  // namespace ails::test

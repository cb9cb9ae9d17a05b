// The evolution loop end to end on the bundled instances with a tiny budget:
// offline, reproducible, resumable after a stop and after kill -9, and with
// an LLM on loopback whose recorded run a replay reproduces exactly.

#include "evolve/Evolution.h"
#include "evolve/LlmGenerator.h"
#include "evolve/OfflineGenerator.h"
#include "evolve/SeedHeuristics.h"
#include "loader/HeuristicLoader.h"
#include "solver/InputError.h"
#include "tests/dsl/DslTestSupport.h"
#include "tests/evolve/EvolveTestSupport.h"
#include "tests/evolve/LoopbackServer.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <sys/wait.h>

namespace ails::test {
namespace {

using namespace evolve;
namespace fs = std::filesystem;

// Duplicate detection compares canonical text, helpers included.
TEST(Evolution, ProgramsEqualUpToFormattingAreDuplicatesHelpersIncluded) {
  const auto a = compileText(
      "fn far(c: customer) -> float {\n    return dist(c, depot())\n}\n"
      "ruin a() {\n    select(random_customer())\n    let d = far(random_customer())\n}\n");
  const auto b = compileText(
      "# the same, written otherwise\nfn far(c:customer)->float{return dist(c,depot())}\n"
      "ruin b() { select(random_customer()); let d = far(random_customer()) }");
  const auto otherHelper = compileText(
      "fn far(c: customer) -> float {\n    return dist(depot(), c)\n}\n"
      "ruin a() {\n    select(random_customer())\n    let d = far(random_customer())\n}\n");
  ASSERT_TRUE(a && b && otherHelper);
  EXPECT_EQ(identityOf(*a), identityOf(*b));
  EXPECT_NE(identityOf(*a), identityOf(*otherHelper));
}

double bestKnown(const std::string& name) {
  std::ifstream in(std::string(AILS_INSTANCES_DIR) + "/bks.csv");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(name + ",", 0) == 0) return std::stod(line.substr(line.rfind(',') + 1));
  ADD_FAILURE() << "no BKS for " << name;
  return 1;
}

EvolveConfig smallConfig() {
  EvolveConfig c;
  c.populationSize = 4;
  c.generations = 2;
  c.offspringPerOperator = 2;
  for (const char* name : {"X-n101-k25", "X-n148-k46"})
    c.instances.push_back({name, std::string(AILS_INSTANCES_DIR) + "/" + name + ".vrp", bestKnown(name)});
  c.seeds = {1, 2};
  c.budget = {60, 0, 2'000'000};
  for (const auto& s : builtinSeeds()) {
    c.seedNames.push_back(s.name);
    c.seedSources.push_back(s.text);
  }
  c.backend = loader::defaultBackend();
  return c;
}

std::string runOffline(const std::string& path, const EvolveConfig& config) {
  Archive archive = Archive::create(path, toJson(config));
  OfflineGenerator generator;
  Evolution(archive, config, generator, nullptr, 2).run();
  return fingerprint(archive);
}

TEST(Evolution, OfflineRunEndsWithAPopulationOfEvaluatedHeuristics) {
  const EvolveConfig config = smallConfig();
  const std::string path = freshPath("offline.sqlite");
  runOffline(path, config);
  const Archive archive = Archive::open(path);
  const auto candidates = archive.candidates();
  ASSERT_EQ(candidates.size(), 4u + 2u * 8u);  // the initial population, then 4 operators x 2 per generation
  for (const auto& c : candidates) {
    EXPECT_NE(c.status, CandidateStatus::Generated);
    EXPECT_NE(c.status, CandidateStatus::Pending);
    const auto runs = archive.evaluations(c.id);
    if (c.status == CandidateStatus::Evaluated) {
      EXPECT_EQ(runs.size(), 4u);
      ASSERT_TRUE(c.fitness);
      double sum = 0;
      for (const auto& r : runs) sum += r.result.gap;
      EXPECT_NEAR(*c.fitness, sum / 4, 1e-12);
    } else {
      EXPECT_FALSE(c.fitness) << statusName(c.status);
    }
    if (c.status == CandidateStatus::EarlyStopped) {
      EXPECT_LT(runs.size(), 4u);
    }
    if (c.status == CandidateStatus::Duplicate) {
      // Screened out before any run, or after the first instance's two runs
      // repeated those of a candidate of an earlier generation.
      ASSERT_TRUE(runs.empty() || runs.size() == 2u) << runs.size();
      const auto twin =
          std::find_if(candidates.begin(), candidates.end(), [&](const auto& d) { return d.id == c.duplicateOf; });
      ASSERT_NE(twin, candidates.end());
      if (runs.size() == 2u) {
        EXPECT_LT(twin->generation, c.generation);
        const auto twinRuns = archive.evaluations(twin->id);
        for (int k = 0; k < 2; ++k) {
          EXPECT_EQ(runs[k].result.cost, twinRuns[k].result.cost);
          EXPECT_EQ(runs[k].result.iterationOfBest, twinRuns[k].result.iterationOfBest);
        }
      }
    }
  }
  const auto last = archive.population(2);
  ASSERT_TRUE(last);
  EXPECT_LE(last->size(), 4u);
  // The population never gets worse: its best is the best evaluated so far.
  double best = 1e9;
  for (const auto& c : candidates)
    if (c.fitness) best = std::min(best, *c.fitness);
  for (const auto& c : candidates)
    if (c.id == last->front()) {
      EXPECT_DOUBLE_EQ(*c.fitness, best);
    }
}

TEST(Evolution, TheSameConfigurationGivesTheSameArchive) {
  const EvolveConfig config = smallConfig();
  EXPECT_EQ(runOffline(freshPath("first.sqlite"), config), runOffline(freshPath("second.sqlite"), config));
}

TEST(Evolution, ACandidateThatFaultsEarnsNoFitness) {
  EvolveConfig config = smallConfig();
  config.generations = 0;
  config.populationSize = 2;
  config.seedNames = {"endless.rh", "short.rh"};
  config.seedSources = {"ruin endless() {\n    while true {\n    }\n}\n",
                        "ruin short() {\n    select(random_customer())\n}\n"};
  config.budget.fuel = 10'000;
  const std::string path = freshPath("faulty.sqlite");
  runOffline(path, config);
  const Archive archive = Archive::open(path);
  for (const auto& c : archive.candidates()) {
    EXPECT_EQ(c.status, CandidateStatus::Faulty) << c.source;
    EXPECT_FALSE(c.fitness);
    EXPECT_FALSE(c.diagnostics.empty());
  }
  EXPECT_NE(archive.candidates()[0].diagnostics.find("R1"), std::string::npos) << archive.candidates()[0].diagnostics;
  EXPECT_NE(archive.candidates()[1].diagnostics.find("selected 1 of"), std::string::npos)
      << archive.candidates()[1].diagnostics;
}

TEST(Evolution, ResumesAStoppedRunWithoutRedoingWork) {
  const EvolveConfig config = smallConfig();
  const std::string referencePath = freshPath("reference.sqlite");
  const std::string reference = runOffline(referencePath, config);

  const std::string path = freshPath("stopped.sqlite");
  std::size_t runsBefore = 0;
  {
    Archive archive = Archive::create(path, toJson(config));
    OfflineGenerator generator;
    Evolution evolution(archive, config, generator, nullptr, 2);
    std::atomic<bool> done{false};
    std::thread watcher([&] {
      while (!done && archive.allEvaluations().size() < 12) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      evolution.requestStop();
    });
    evolution.run();
    done = true;
    watcher.join();
    runsBefore = archive.allEvaluations().size();
    ASSERT_FALSE(archive.population(2)) << "the run finished before it could be stopped";
  }
  Archive archive = Archive::open(path);
  const auto before = archive.allEvaluations();
  OfflineGenerator generator;
  Evolution(archive, configFromJson(archive.config()), generator, nullptr, 2).run();
  EXPECT_EQ(fingerprint(archive), reference);
  // Every run stored before the stop is still there, unchanged (a second
  // evaluation of a run would also violate the archive's primary key).
  EXPECT_GE(archive.allEvaluations().size(), runsBefore);
  expectKeptAsTheyWere(before, archive.allEvaluations(), Archive::open(referencePath).allEvaluations());
}

TEST(Evolution, ResumesAfterKill9WithNothingLost) {
  auto command = [](const std::string& path) {
    std::vector<std::string> args = smallEvolveCommand(path, 60);
    args.insert(args.end(), {"--jobs", "2"});
    return args;
  };
  const std::string referencePath = freshPath("cli-reference.sqlite");
  ASSERT_EQ(waitFor(spawn(command(referencePath))), 0);

  const std::string path = freshPath("killed.sqlite");
  const pid_t pid = spawn(command(path));
  waitForRuns(path, 15, 30);  // then kill it in the middle of its evaluations
  ::kill(pid, SIGKILL);
  const int status = waitFor(pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  const auto before = Archive::open(path).allEvaluations();
  const auto candidatesBefore = Archive::open(path).candidates();
  ASSERT_FALSE(Archive::open(path).population(2));

  ASSERT_EQ(waitFor(spawn({AILS_BINARY, "evolve", "--resume", "--archive", path, "--instances-dir", AILS_INSTANCES_DIR,
                           "--quiet"})),
            0);
  const Archive resumed = Archive::open(path);
  EXPECT_EQ(fingerprint(resumed), fingerprint(Archive::open(referencePath)));
  expectKeptAsTheyWere(before, resumed.allEvaluations(), Archive::open(referencePath).allEvaluations());
  EXPECT_GE(resumed.candidates().size(), candidatesBefore.size());
}

// A scripted model: new programs (some that do not check at first), repairs,
// and pre-screen verdicts.
CannedResponse scriptedModel(const std::string& body) {
  static std::atomic<int> counter{0};
  const int k = counter++;
  const auto request = nlohmann::json::parse(body);
  const std::string last = request["messages"].back()["content"];
  if (last.find("VERDICT") != std::string::npos)
    return {
        200, chatReply(k % 3 == 0 ? "It scatters removals.\nVERDICT: NO" : "Looks promising.\nVERDICT: YES"), {}, 0};
  const std::string valid =
      "{Takes the " + std::to_string(k % 7 + 2) +
      " nearest customers of random centres.}\n```rh\nruin centres(run: int = " + std::to_string(k % 7 + 2) +
      ") {\n    let target = min(omega, num_customers())\n    while count() < target {\n"
      "        let centre = random_customer()\n        select(centre)\n        let taken = 0\n"
      "        for c in neighbours(centre) {\n            if taken >= run or count() >= target {\n"
      "                break\n            }\n            if select(c) {\n                taken += 1\n"
      "            }\n        }\n    }\n}\n```\n";
  if (last.find("does not pass the .rh checker") != std::string::npos) return {200, chatReply(valid), {}, 0};
  if (k % 4 == 1) return {200, chatReply("{Broken.}\n```rh\nruin broken() {\n    let x = 1 + true\n}\n```"), {}, 0};
  if (k % 9 == 5) return {503, "overloaded", {}, 0};
  return {200, chatReply(valid, 100 + k, 50), {}, 0};
}

TEST(Evolution, AnLlmRunIsRecordedAndItsReplayReproducesIt) {
  LoopbackServer server;
  server.setResponder(scriptedModel);
  EvolveConfig config = smallConfig();
  config.llm.baseUrl = server.baseUrl();
  config.llm.concurrency = 1;
  config.llm.backoffSeconds = 0.01;
  config.llm.repairTurns = 1;
  config.prescreenVotes = 3;
  config.prescreenAudit = 0.5;
  const std::string recordedPath = freshPath("llm.sqlite");
  std::string recorded;
  {
    Archive archive = Archive::create(recordedPath, toJson(config));
    LlmGenerator llm(config, archive);
    Evolution(archive, config, llm, &llm, 2).run();
    recorded = fingerprint(archive);
    EXPECT_GT(llm.tokensUsed(), 0);
    const auto calls = archive.llmCalls();
    EXPECT_TRUE(std::any_of(calls.begin(), calls.end(), [](const auto& c) { return c.purpose == "repair"; }));
    EXPECT_TRUE(std::any_of(calls.begin(), calls.end(), [](const auto& c) { return c.purpose == "vote"; }));
    // A repair turn carries the checker's diagnostics back.
    bool sawDiagnostics = false;
    for (const auto& c : calls)
      if (c.purpose == "repair") sawDiagnostics |= c.request.find("error[E3") != std::string::npos;
    EXPECT_TRUE(sawDiagnostics);
    EXPECT_FALSE(archive.prescreens().empty());
  }
  const int requests = server.requestCount();

  EvolveConfig replay = configFromJson(Archive::open(recordedPath).config());
  replay.replayFrom = recordedPath;
  Archive archive = Archive::create(freshPath("replay.sqlite"), toJson(replay));
  LlmGenerator llm(replay, archive);
  Evolution(archive, replay, llm, &llm, 2).run();
  EXPECT_EQ(fingerprint(archive), recorded);
  EXPECT_EQ(server.requestCount(), requests) << "a replay must not call the LLM";
}

TEST(Evolution, AReplayOfARunWithoutTheAnswerIsAClearError) {
  EvolveConfig config = smallConfig();
  const std::string emptyRun = freshPath("no-answers.sqlite");
  Archive::create(emptyRun, toJson(config));
  config.replayFrom = emptyRun;
  Archive archive = Archive::create(freshPath("replay-missing.sqlite"), toJson(config));
  LlmGenerator llm(config, archive);
  EXPECT_THROW(Evolution(archive, config, llm, &llm, 1).run(), solver::InputError);
}

}  // namespace
}  // namespace ails::test

#pragma once
// Everything that determines an evolution run. It is stored in the archive
// as JSON when a run starts, and a resumed or replayed run reads it back, so
// that the same configuration always gives the same archive.

#include "evolve/Evaluator.h"
#include "loader/Backend.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ails::evolve {

// How a candidate's evaluation ends early (CandidateJudge.h says how each decides).
enum class EarlyStopRule { PairedTest, Paper };
const char* earlyStopRuleName(EarlyStopRule rule);  // "paired-test", "paper"
std::optional<EarlyStopRule> earlyStopRuleNamed(std::string_view name);

struct LlmSettings {
  std::string baseUrl;  // e.g. http://127.0.0.1:8080/v1 ; empty: offline generator
  std::string model = "gpt-4o";
  std::string apiKeyEnv = "OPENAI_API_KEY";
  double temperature = 1.0;
  int maxTokens = 2048;
  std::string maxTokensField = "max_completion_tokens";  // or max_tokens (LlmServer.h says which server takes which)
  double timeoutSeconds = 120;
  int retries = 4;
  double backoffSeconds = 2.0;  // first retry delay when there is no Retry-After; doubles each time
  int concurrency = 4;
  // none | llama (llama.cpp's "grammar") | vllm ("structured_outputs": {"grammar"}, vLLM 0.12 and later)
  // | vllm-guided ("guided_grammar", vLLM before 0.12)
  std::string grammar = "none";
  std::string server = "generic";  // the kind of server (LlmServer.h), resolved when the run starts
  int repairTurns = 2;
};

struct EvolveConfig {
  int populationSize = 25;
  int generations = 10;
  int offspringPerOperator = 0;  // 0: the population size (the paper: 4 x 25 per generation)
  std::vector<std::string> operators{"O1", "O2", "O3", "O4"};
  int parentsShown = 3;                          // parents an O1 or O2 prompt shows
  std::string parentSelection = "proportional";  // proportional (to 1/gap) | rank (EoH: 1/(rank + N))
  int diversitySlots = 1;                        // population places drawn at random from the non-elite
  std::vector<TrainingInstance> instances;
  std::vector<std::uint64_t> seeds{1, 2};
  EvaluationBudget budget{1000, 0, 5'000'000};
  bool earlyStop = true;
  EarlyStopRule earlyStopRule = EarlyStopRule::PairedTest;
  int earlyStopMinRuns = 10;     // paired-test: runs before the first check
  double earlyStopZ = 1.0;       // paired-test: how optimistic the prediction of the runs left is (docs/EVOLVE.md)
  double earlyStopFloor = 0.5;   // paper: stop with probability in [p, p + 0.1]
  int prescreenVotes = 0;        // Vote-n; 0 is off
  double prescreenAudit = 0.25;  // share of "no" votes evaluated anyway, to measure precision
  std::uint64_t seed = 1;
  std::vector<std::string> seedNames;              // the seed heuristics, as given
  std::vector<std::string> seedSources;            // and their text
  loader::Backend backend = loader::Backend::Jit;  // a build without the JIT runs the interpreter
  LlmSettings llm;
  std::string replayFrom;           // an archive whose LLM answers are replayed
  int offlineGeneratorVersion = 2;  // OfflineGenerator.h; archives from before it have 1

  int offspringPerGeneration() const {
    return static_cast<int>(operators.size()) * (offspringPerOperator > 0 ? offspringPerOperator : populationSize);
  }
};

std::string toJson(const EvolveConfig& config);
EvolveConfig configFromJson(const std::string& json);  // throws InputError

}  // namespace ails::evolve

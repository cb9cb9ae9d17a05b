#include "app/EvolveCommand.h"

#include "app/ArchivedInstances.h"
#include "app/BestKnown.h"
#include "app/ConfigFile.h"
#include "app/EarlyStopReport.h"
#include "app/EvolveFidelity.h"
#include "app/EvolveHtmlReport.h"
#include "app/EvolveReport.h"
#include "app/EvolveResume.h"
#include "app/InstancePaths.h"
#include "app/OptionChecks.h"
#include "app/ProgressLine.h"
#include "app/Protocols.h"
#include "evolve/Archive.h"
#include "evolve/Evolution.h"
#include "evolve/LlmGenerator.h"
#include "evolve/LlmServer.h"
#include "evolve/OfflineGenerator.h"
#include "evolve/SeedHeuristics.h"
#include "loader/Backend.h"
#include "loader/ProgramLoader.h"
#include "solver/InputError.h"
#ifdef AILS_HAVE_MPI
#include "evolve/mpi/Coordinator.h"
#endif

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <thread>

#include <unistd.h>

namespace ails::app {
namespace fs = std::filesystem;

namespace {

evolve::Evolution* runningEvolution = nullptr;
evolve::LlmGenerator* runningLlm = nullptr;

// The first Ctrl-C ends the run after the evaluations under way (and ends a
// wait for an LLM endpoint that is down); a second one ends it at once, which
// loses nothing either (the archive is as after kill -9).
void onInterrupt(int) {
  static volatile std::sig_atomic_t interrupted = 0;
  if (interrupted) _exit(130);
  interrupted = 1;
  if (runningEvolution) runningEvolution->requestStop();
  if (runningLlm) runningLlm->stopWaiting();
}

// Whom Ctrl-C reaches while a run is under way.
class InterruptTarget {
 public:
  InterruptTarget(evolve::Evolution& evolution, evolve::LlmGenerator* llm) {
    runningEvolution = &evolution;
    runningLlm = llm;
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
  }
  ~InterruptTarget() { runningEvolution = nullptr, runningLlm = nullptr; }
  InterruptTarget(const InterruptTarget&) = delete;
  InterruptTarget& operator=(const InterruptTarget&) = delete;
};

evolve::OutagePolicy outagePolicy(const EvolveArgs& a) {
  evolve::OutagePolicy policy;
  policy.limitSeconds = a.llmOutageLimit;
  policy.report = [](const std::string& line) {
    static const bool terminal = ::isatty(2);
    std::fprintf(stderr, "%s%s\n", terminal ? "\r\033[K" : "", line.c_str());  // below the progress line
  };
  return policy;
}

// Redrawn in place on a terminal; into a log, one line every 30 seconds.
void drawProgress(const evolve::EvolutionProgress& p) {
  static const bool terminal = ::isatty(2);
  static auto lastLine = std::chrono::steady_clock::now() - std::chrono::hours(1);
  const auto now = std::chrono::steady_clock::now();
  if (!terminal && now - lastLine < std::chrono::seconds(30)) return;
  lastLine = now;
  char best[32] = "-", worst[32] = "-";
  if (p.best) std::snprintf(best, sizeof best, "%.3f%%", *p.best);
  if (p.worst) std::snprintf(worst, sizeof worst, "%.3f%%", *p.worst);
  std::fprintf(stderr,
               "%sgeneration %d/%d | done %d, queued %d | candidates %d | best %s, worst in population %s | tokens "
               "%lld | CPU %s | left ~%s%s",
               terminal ? "\r\033[K" : "", p.generation, p.generations, p.done, p.queued, p.totalCandidates, best,
               worst, p.tokens, formatClock(p.cpuSeconds).c_str(), formatClock(p.secondsLeft).c_str(),
               terminal ? "" : "\n");
  std::fflush(stderr);
}

#ifdef AILS_HAVE_MPI
std::string describeMpiRun(const evolve::mpi::CoordinatorStats& s) {
  const auto mean = [](long long bytes, long long count) {
    return count > 0 ? static_cast<double>(bytes) / static_cast<double>(count) : 0.0;
  };
  char text[600];
  std::snprintf(text, sizeof text,
                "MPI: %d evaluator ranks started, %d lost (%lld runs handed out again)\n"
                "messages: %lld tasks of %.0f bytes on average (%lld carried a candidate's source, %.0f bytes each), "
                "%lld results of %.0f bytes\n"
                "coordinator CPU per task: %.0f us handing out, %.0f us receiving; %.1f s polling while nothing came\n",
                s.evaluators, s.lostEvaluators, s.lostRuns, s.tasks, mean(s.taskBytes, s.tasks), s.sourcesSent,
                mean(s.sourceBytes, s.sourcesSent), s.results, mean(s.resultBytes, s.results),
                1e6 * s.dispatchCpuSeconds / std::max(1.0, static_cast<double>(s.tasks)),
                1e6 * s.receiveCpuSeconds / std::max(1.0, static_cast<double>(s.tasks)), s.idleCpuSeconds);
  return text;
}
#endif

std::string instancesDirOf(const EvolveArgs& a) {
  return a.instancesDir.empty() ? defaultInstancesDir() : a.instancesDir;
}

void setBudget(evolve::EvolveConfig& c, const EvolveArgs& a) {
  if (a.seconds > 0)
    c.budget = {0, a.seconds, c.budget.fuel, 0};
  else if (a.iterationsPerCustomer > 0)
    c.budget = {0, 0, c.budget.fuel, a.iterationsPerCustomer};
  else
    c.budget = {a.iterations, 0, c.budget.fuel, 0};
}

// --instance, else the protocol's instances.
std::vector<evolve::TrainingInstance> trainingSet(const EvolveArgs& a) {
  if (!a.instanceNames.empty()) return namedInstances(a.instanceNames, instancesDirOf(a));
  const auto protocol = findProtocol(a.protocol);
  if (!protocol) throw solver::InputError("--protocol: unknown protocol " + a.protocol + " (see ails bench --list)");
  return namedInstances(protocol->instances, instancesDirOf(a));
}

// A replay takes the recorded answers; it may evaluate them otherwise (another
// budget, other seeds or instances, another early stopping), but what shapes
// the run and the requests stays as recorded.
void applyReplayOverrides(evolve::EvolveConfig& c, const EvolveArgs& a, const CLI::App& cmd) {
  for (const char* fixed :
       {"--population", "--generations", "--offspring-per-operator", "--operators", "--parents-shown",
        "--parent-selection", "--diversity-slots", "--seed-heuristic", "--seed", "--llm-url", "--llm-model",
        "--llm-temperature", "--llm-max-tokens", "--llm-grammar", "--llm-server", "--llm-max-tokens-field",
        "--repair-turns", "--prescreen-votes", "--prescreen-audit"})
    if (cmd.count(fixed) > 0)
      throw solver::InputError(std::string("--replay keeps the recorded run's ") + fixed +
                               "; only the evaluation can change (--instance, --protocol, --seeds, --iterations, "
                               "--iterations-per-customer, --time, --fuel, --backend and the early-stop options)");
  if (cmd.count("--instance") > 0 || cmd.count("--protocol") > 0) c.instances = trainingSet(a);
  if (cmd.count("--seeds") > 0) c.seeds = a.config.seeds;
  if (cmd.count("--iterations") > 0 || cmd.count("--time") > 0 || cmd.count("--iterations-per-customer") > 0)
    setBudget(c, a);
  if (cmd.count("--fuel") > 0) c.budget.fuel = a.config.budget.fuel;
  if (cmd.count("--backend") > 0)
    c.backend = a.backend == "jit" ? loader::defaultBackend() : loader::Backend::Interpreter;
  if (cmd.count("--no-early-stop") > 0) c.earlyStop = false;
  if (cmd.count("--early-stop-rule") > 0) c.earlyStopRule = *evolve::earlyStopRuleNamed(a.earlyStopRule);
  if (cmd.count("--early-stop-min-runs") > 0) c.earlyStopMinRuns = a.config.earlyStopMinRuns;
  if (cmd.count("--early-stop-z") > 0) c.earlyStopZ = a.config.earlyStopZ;
  if (cmd.count("--early-stop-floor") > 0) c.earlyStopFloor = a.config.earlyStopFloor;
}

// --llm-url, else $OPENAI_BASE_URL (as OpenAI's clients read it: the base
// including /v1); then the server's kind and the field that limits an answer.
void resolveLlm(evolve::LlmSettings& llm, const EvolveArgs& a) {
  if (llm.baseUrl.empty())
    if (const char* url = std::getenv("OPENAI_BASE_URL"); url && *url) {
      llm.baseUrl = url;
      std::fprintf(stderr, "LLM endpoint from OPENAI_BASE_URL: %s\n", url);
    }
  if (llm.baseUrl.empty()) return;
  const evolve::LlmServer server =
      a.llmServer == "auto" ? evolve::guessLlmServer(llm.baseUrl, llm.grammar) : *evolve::llmServerNamed(a.llmServer);
  llm.server = evolve::llmServerName(server);
  llm.maxTokensField = a.llmMaxTokensField.empty() ? evolve::defaultMaxTokensField(server) : a.llmMaxTokensField;
}

// Resolves names, budgets and seed heuristics into the configuration the archive stores.
evolve::EvolveConfig buildConfig(const EvolveArgs& a) {
  evolve::EvolveConfig c = a.config;
  resolveLlm(c.llm, a);
  c.instances = trainingSet(a);
  setBudget(c, a);
  c.earlyStop = !a.noEarlyStop;
  c.earlyStopRule = *evolve::earlyStopRuleNamed(a.earlyStopRule);
  if (a.seedHeuristics.empty()) {
    for (const auto& s : evolve::builtinSeeds()) {
      c.seedNames.push_back(s.name);
      c.seedSources.push_back(s.text);
    }
  } else {
    for (const auto& path : a.seedHeuristics) {
      loader::loadProgram(path);  // a seed that does not check is an error now, not a silent skip
      c.seedNames.push_back(fs::path(path).filename().string());
      c.seedSources.push_back(loader::readHeuristicFile(path));
    }
  }
  for (const auto& op : c.operators)
    if (!evolve::parseOperator(op))
      throw solver::InputError("--operators: unknown operator " + op + " (O1, O2, O3, O4)");
  if (c.operators.empty()) throw solver::InputError("--operators: at least one operator");
  c.backend = a.backend == "jit" ? loader::defaultBackend() : loader::Backend::Interpreter;
  return c;
}

}  // namespace

EvolveCommands addEvolveCommands(CLI::App& app, EvolveArgs& a) {
  evolve::EvolveConfig& c = a.config;
  CLI::App* cmd = app.add_subcommand(
      "evolve",
      "Evolve ruin heuristics (.rh) as AILS-AHD does: a population improved by operators O1-O4, each candidate "
      "scored by the mean gap of AILS runs on training instances. Offline (no LLM) unless --llm-url is given. "
      "Options may also come from a TOML file (--config), one key per long option name under [evolve].");
  // CLI11 reads configuration files at the top level only; fallthrough lets
  // `ails evolve --config run.toml` reach it.
  app.set_config("--config", "",
                 "Read options from a TOML file: keys are long option names, in a section per command ([evolve], "
                 "[evolve.validate]); an unknown key or section is an error");
  app.config_formatter(std::make_shared<StrictTomlConfig>(app));
  cmd->fallthrough();
  cmd->add_option("--archive", a.archive, "SQLite archive that records the whole run")->capture_default_str();
  cmd->add_flag("--resume", a.resume,
                "Continue the run recorded in --archive with the configuration recorded there (other run options are "
                "ignored, except a larger --generations)");
  cmd->add_option("--replay", c.replayFrom,
                  "Repeat the run recorded in this archive with its configuration, taking the LLM's answers from it "
                  "(no LLM needed); writes a new --archive. --instance, --seeds, --iterations, --time, --fuel, "
                  "--backend and the early-stop options given with it change how the answers are evaluated");
  cmd->add_option("--population", c.populationSize, "Population size")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000));
  cmd->add_option("--generations", c.generations,
                  "Generations after the initial population (with --resume: extend the run to this many)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000))
      ->each([&a](const std::string&) { a.generationsGiven = true; });
  cmd->add_option("--offspring-per-operator", c.offspringPerOperator,
                  "Offspring each operator makes per generation (default: the population size, as the paper)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--operators", c.operators, "Operators to use, among O1 O2 O3 O4")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--parents-shown", c.parentsShown, "Parents an O1 or O2 request gets")
      ->capture_default_str()
      ->check(CLI::Range(1, 10));
  cmd->add_option("--parent-selection", c.parentSelection,
                  "proportional: probability proportional to 1/fitness (the paper); rank: EoH's 1/(rank + N)")
      ->capture_default_str()
      ->check(CLI::IsMember({"proportional", "rank"}));
  cmd->add_option("--diversity-slots", c.diversitySlots,
                  "Population places given to random non-elite candidates, for diversity")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--instance", a.instanceNames, "Training instances instead of --protocol's")->delimiter(',');
  cmd->add_option("--protocol,-p", a.protocol,
                  "Training instances: a protocol of `ails bench --list` (TRAIN10: the paper's 10)")
      ->capture_default_str();
  cmd->add_option("--instances-dir", a.instancesDir,
                  "Folder with X/ and bks.csv (default: $AILS_INSTANCES, else ../shared/instances, "
                  "../../shared/instances or instances)");
  cmd->add_option("--seeds", c.seeds, "Solver seeds per training instance")->delimiter(',')->capture_default_str();
  cmd->add_option("--iterations", a.iterations, "AILS iterations per evaluation run (reproducible fitness)")
      ->capture_default_str()
      ->check(positiveNumber());
  CLI::Option* perCustomer =
      cmd->add_option("--iterations-per-customer", a.iterationsPerCustomer,
                      "AILS iterations per customer of the instance per run, instead of --iterations (a budget scaled "
                      "with n, reproducible too)")
          ->check(positiveNumber());
  cmd->add_option("--time", a.seconds,
                  "Seconds per evaluation run instead of iterations (fitness then depends on load)")
      ->check(positiveNumber())
      ->excludes(perCustomer);
  perCustomer->excludes(cmd->get_option("--iterations"));
  cmd->add_option("--fuel", c.budget.fuel, "Loop back edges allowed per ruin call")
      ->capture_default_str()
      ->check(positiveNumber());
  cmd->add_option("--backend", a.backend,
                  "jit (LLVM; falls back to interp when not built in) or interp (the reference interpreter)")
      ->capture_default_str()
      ->check(CLI::IsMember({"jit", "interp"}));
  cmd->add_flag("--no-early-stop", a.noEarlyStop, "Evaluate every candidate on every run");
  cmd->add_option("--early-stop-rule", a.earlyStopRule,
                  "paired-test: stop a candidate once it is worse than the population's worst member on the same runs "
                  "by more than --early-stop-z standard errors of the differences; paper: the paper's random stop")
      ->capture_default_str()
      ->check(CLI::IsMember({"paired-test", "paper"}));
  cmd->add_option("--early-stop-min-runs", c.earlyStopMinRuns, "paired-test: runs before the first check")
      ->capture_default_str()
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--early-stop-z", c.earlyStopZ,
                  "paired-test: standard errors by which the mean difference must exceed 0 to stop")
      ->capture_default_str()
      ->check(nonNegativeNumber());
  cmd->add_option("--early-stop-floor", c.earlyStopFloor,
                  "paper: runs worse on average than the worst member's stop the evaluation with probability in [p, p "
                  "+ 0.1]; this is p")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--seed-heuristic", a.seedHeuristics,
                  "Initial .rh heuristics (repeatable; default: the paper's seed, which is AILS-II's concentric and "
                  "sequential in one function, and each of them alone)");
  cmd->add_option("--seed", c.seed, "Seed of the evolution's own random choices")->capture_default_str();
  cmd->add_option("--jobs,-j", a.jobs,
                  "Parallel evaluations (default: one per core); under MPI, threads per evaluator rank (default: its "
                  "share of its node's cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option(
         "--mpi-timeout", a.mpiTimeout,
         "Under MPI: seconds without a message after which a rank is taken as lost and its runs go to other ranks")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 86400.0));
  cmd->add_option("--llm-url", c.llm.baseUrl,
                  "OpenAI-compatible endpoint, the base with /v1 that requests add /chat/completions to, e.g. "
                  "http://127.0.0.1:8080/v1 (llama.cpp), http://127.0.0.1:11434/v1 (Ollama), a vLLM server or "
                  "https://api.openai.com/v1 (default: $OPENAI_BASE_URL; with neither, the offline generator is used)");
  cmd->add_option("--llm-server", a.llmServer,
                  "The kind of server behind --llm-url, for the token-limit field and a warning when it ignores the "
                  "grammar: openai, vllm, llama.cpp, ollama, generic, or auto (api.openai.com by its host, Ollama by "
                  "port 11434, else the server --llm-grammar names, else generic)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "generic", "openai", "vllm", "llama.cpp", "ollama"}));
  cmd->add_option("--llm-model", c.llm.model, "Model name sent with each request")->capture_default_str();
  cmd->add_option("--llm-key-env", c.llm.apiKeyEnv,
                  "Environment variable holding the API key, sent as a Bearer token (unset or empty: no key sent)")
      ->capture_default_str();
  cmd->add_option("--llm-temperature", c.llm.temperature, "Sampling temperature")
      ->capture_default_str()
      ->check(nonNegativeNumber());
  cmd->add_option("--llm-max-tokens", c.llm.maxTokens,
                  "Completion token limit per request; an answer cut off there gets a repair turn")
      ->capture_default_str()
      ->check(CLI::Range(1, 10'000'000));
  cmd->add_option("--llm-max-tokens-field", a.llmMaxTokensField,
                  "The request field that carries --llm-max-tokens: max_completion_tokens (OpenAI's current models "
                  "refuse max_tokens; vLLM reads both) or max_tokens (Ollama ignores max_completion_tokens, llama.cpp "
                  "before February 2026 too). Default: max_tokens for --llm-server ollama and llama.cpp, else "
                  "max_completion_tokens")
      ->check(CLI::IsMember({"max_tokens", "max_completion_tokens"}));
  cmd->add_option("--llm-timeout", c.llm.timeoutSeconds, "Seconds per request before it is retried")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 86400.0));
  cmd->add_option("--llm-retries", c.llm.retries, "Retries of a failed request (backoff, honouring Retry-After)")
      ->capture_default_str()
      ->check(CLI::Range(0, 20));
  cmd->add_option(
         "--llm-backoff", c.llm.backoffSeconds,
         "Seconds before the first retry when the server sends no Retry-After; doubled for each retry, with jitter")
      ->capture_default_str()
      ->check(nonNegativeNumber());
  cmd->add_option("--llm-outage-limit", a.llmOutageLimit,
                  "How long the LLM endpoint may stay down before the run stops, as 90s, 30min or 2h (0: stop once "
                  "--llm-retries are used up). Past the retries, a request that met an outage (no connection, a "
                  "timeout, HTTP 5xx or 429) tries again after pauses doubling from 30 s up to 5 min, a line on "
                  "stderr for each; any other 4xx stops the run at once. Not recorded in the archive: give it again "
                  "with --resume")
      ->transform(durationInSeconds())
      ->default_str(durationWord(a.llmOutageLimit));
  cmd->add_option("--llm-concurrency", c.llm.concurrency, "Requests in flight at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--llm-grammar", c.llm.grammar,
                  "Grammar-constrained decoding with grammar/rh.gbnf: none; llama (llama.cpp's \"grammar\"); vllm "
                  "(\"structured_outputs\": {\"grammar\"}, vLLM 0.12 and later, which ignore guided_grammar); "
                  "vllm-guided (\"guided_grammar\", vLLM before 0.12). OpenAI and Ollama take none of them")
      ->capture_default_str()
      ->check(CLI::IsMember({"none", "llama", "vllm", "vllm-guided"}));
  cmd->add_option("--repair-turns", c.llm.repairTurns,
                  "Times an answer that does not check is sent back with its errors")
      ->capture_default_str()
      ->check(CLI::Range(0, 10));
  cmd->add_option("--prescreen-votes", c.prescreenVotes,
                  "The paper's Vote-n: n LLM judgements before evaluating a candidate (0: off; needs --llm-url)")
      ->capture_default_str()
      ->check(CLI::Range(0, 15));
  cmd->add_option("--prescreen-audit", c.prescreenAudit,
                  "Share of candidates voted down that are evaluated anyway, to measure the vote's precision")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--quiet,-q", a.quiet, "No progress line");
  cmd->add_flag("--no-validate", a.noValidate,
                "Skip the validation stage at the end of the run (`ails evolve validate` with its defaults)");

  CLI::App* report =
      cmd->add_subcommand("report", "Per-generation fitness, operator rates, tokens, CPU time, pre-screen precision");
  report->add_option("archive", a.target, "The run's archive")->required();
  report->add_option("--svg", a.svg, "Write the evolution plot (every candidate's fitness, by kind) here");
  report->add_option("--html", a.html,
                     "Write a self-contained HTML page here: the plots, the lineage, the tables, and each candidate's "
                     "code, diff against its parents and runs");
  report->add_flag("--early-stop-sweep", a.earlyStopSweep,
                   "For a run evaluated in full: the false-stop rate and saving of a grid of early-stop rules");
  CLI::App* exportBest = cmd->add_subcommand("export", "Write the best evaluated heuristics as .rh files");
  exportBest->add_option("archive", a.target, "The run's archive")->required();
  exportBest->add_option("--top,-k", a.top, "How many")->capture_default_str()->check(CLI::Range(1, 10000));
  exportBest->add_option("--out", a.outDir, "Folder to write them to")->capture_default_str();
  ValidateArgs& v = a.validate;
  CLI::App* validate = cmd->add_subcommand(
      "validate",
      "Race the top candidates by training fitness and the seeds on instances the training did not see, at a "
      "higher fidelity; the result goes into the archive, and report and export rank by it");
  validate->add_option("archive", a.target, "The run's archive")->required();
  validate->add_option("--top,-k", v.top, "Candidates in the race besides the seeds")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  validate->add_option("--protocol,-p", v.protocol, "Validation instances: a protocol of `ails bench --list`")
      ->capture_default_str();
  validate->add_option("--instance", v.instances, "Validation instances instead of the protocol's")->delimiter(',');
  validate->add_option("--instances-dir", v.instancesDir, "Folder with X/ and bks.csv (as for the run)");
  validate->add_option("--seeds", v.seeds, "Solver seeds per instance")->delimiter(',')->capture_default_str();
  validate
      ->add_option("--iterations-per-customer", v.iterationsPerCustomer,
                   "A run's budget: this many AILS iterations per customer of the instance")
      ->capture_default_str()
      ->check(positiveNumber());
  validate->add_option("--alpha", v.alpha, "Significance at which a candidate leaves the race")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  validate
      ->add_option("--first-test", v.firstTest, "Blocks (instance, seed) before the first test (0: one per instance)")
      ->capture_default_str()
      ->check(nonNegativeNumber());
  validate->add_option("--jobs,-j", v.jobs, "Parallel runs (default: one per core)")->check(CLI::Range(1, 1024));
  validate->add_flag("--quiet,-q", v.quiet, "No progress line");
  CLI::App* fidelity = cmd->add_subcommand(
      "fidelity",
      "Spearman correlation of training rank and validation rank: of a validated archive's own training budget and of "
      "replays of the same run at other budgets");
  fidelity->add_option("archive", a.target, "The validated archive (validate with --alpha 0 so that all run)")
      ->required();
  fidelity->add_option("others", a.others, "Replays of the run at other training budgets");
  return {cmd, report, exportBest, validate, fidelity};
}

int runEvolve(EvolveArgs& a, const CLI::App& cmd) {
#ifndef AILS_HAVE_MPI
  // Every rank would run its own evolution into the same archive.
  for (const char* size : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(size); value && std::atoi(value) > 1)
      throw solver::InputError("this ails was built without MPI (AILS_WITH_MPI=OFF): run `ails evolve` without mpirun");
#endif
  std::optional<evolve::Archive> archive;
  evolve::EvolveConfig config;
  const std::string instancesDir = instancesDirOf(a);
  if (a.resume) {
    archive.emplace(evolve::Archive::open(a.archive));
    config = evolve::configFromJson(archive->config());
    resolveInstances(config, instancesDir);
    // More generations extend a run; everything else stays as recorded.
    if (a.generationsGiven && a.config.generations != config.generations) {
      if (a.config.generations < config.generations)
        throw solver::InputError("--resume: the run has " + std::to_string(config.generations) +
                                 " generations; --generations can only extend it");
      config.generations = a.config.generations;
      archive->replaceConfig(evolve::toJson(forArchive(config, instancesDir)));
    }
  } else if (!a.config.replayFrom.empty()) {
    const evolve::Archive recorded = evolve::Archive::openReadOnly(a.config.replayFrom);
    config = evolve::configFromJson(recorded.config());
    applyReplayOverrides(config, a, cmd);
    resolveInstances(config, instancesDir);
    config.replayFrom = a.config.replayFrom;
    archive.emplace(evolve::Archive::create(a.archive, evolve::toJson(forArchive(config, instancesDir))));
  } else {
    config = buildConfig(a);
    if (config.prescreenVotes > 0 && config.llm.baseUrl.empty())
      throw solver::InputError("--prescreen-votes needs an LLM (--llm-url)");
    archive.emplace(evolve::Archive::create(a.archive, evolve::toJson(forArchive(config, instancesDir))));
  }
  std::unique_ptr<evolve::Generator> generator;
  std::unique_ptr<evolve::LlmGenerator> llm;
  // An LLM run (live, or replayed from its recorded answers) or an offline one,
  // which a replay repeats by running the same deterministic generator.
  if (!config.llm.baseUrl.empty()) {
    if (config.replayFrom.empty())
      if (const std::string warning = evolve::ignoredGrammarWarning(
              evolve::llmServerNamed(config.llm.server).value_or(evolve::LlmServer::Generic), config.llm.grammar);
          !warning.empty())
        std::fprintf(stderr, "warning: %s\n", warning.c_str());
    llm = std::make_unique<evolve::LlmGenerator>(config, *archive, outagePolicy(a));
  } else
    generator = std::make_unique<evolve::OfflineGenerator>(config.offlineGeneratorVersion);
  const int workers = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  evolve::RunnerFactory runners;
#ifdef AILS_HAVE_MPI
  const evolve::mpi::Coordinator* coordinator = nullptr;
  if (auto* session = evolve::mpi::Session::current(); session && session->size() > 1)
    runners = [&, session](const evolve::TrainingSet&, const evolve::EvolveConfig& c) {
      const evolve::mpi::CoordinatorOptions options{a.jobs, a.mpiTimeout, std::min(2.0, a.mpiTimeout / 4)};
      auto runner = std::make_unique<evolve::mpi::Coordinator>(*session, c, options);
      coordinator = runner.get();
      return runner;
    };
#endif
  evolve::Evolution evolution(*archive, config, llm ? static_cast<evolve::Generator&>(*llm) : *generator,
                              llm ? llm.get() : nullptr, workers, runners);
  evolve::EvolutionHooks hooks;
  const bool show = !a.quiet;
  if (show) hooks.progress = drawProgress;
  if (llm) hooks.tokens = [&] { return llm->tokensUsed(); };
  try {
    const InterruptTarget interrupts(evolution, llm.get());
    evolution.run(hooks);
  } catch (const evolve::LlmStopped& e) {
    const std::optional<double> limit =
        cmd.count("--llm-outage-limit") > 0 ? std::optional(a.llmOutageLimit) : std::nullopt;
    throw solver::InputError(std::string(e.what()) +
                             "\nthe archive keeps the run so far; once the endpoint answers, continue it with:\n  " +
                             resumeCommand(a.archive, a.instancesDir, limit));
  }
  if (show && ::isatty(2)) std::fputc('\n', stderr);
  std::cout << summarizeEvolution(*archive);
  const evolve::EvaluationStats& stats = evolution.evaluationStats();
  if (stats.runsMade > 0)
    std::printf(
        "evaluation loop: %lld runs made, %lld of them ahead of a verdict that did not need them (%.1f CPU s); per "
        "run: %.0f us of CPU storing and judging, %.0f us in all\n",
        stats.runsMade, stats.runsNotNeeded, stats.notNeededCpuSeconds,
        1e6 * stats.resultCpuSeconds / static_cast<double>(stats.runsMade),
        1e6 * stats.loopCpuSeconds / static_cast<double>(stats.runsMade));
#ifdef AILS_HAVE_MPI
  if (coordinator) std::cout << describeMpiRun(coordinator->stats());
#endif
  if (!a.noValidate && archive->population(config.generations)) {
    ValidateArgs v = a.validate;
    v.instancesDir = instancesDir, v.jobs = a.jobs, v.quiet = a.quiet;
    try {
      std::cout << validationSection(runValidation(*archive, v));
    } catch (const solver::InputError& e) {
      std::cout << "validation skipped: " << e.what() << " (`ails evolve validate ARCHIVE` runs it later)\n";
    }
  }
  return 0;
}

int runEvolveReport(const EvolveArgs& a) {
  const evolve::Archive archive = evolve::Archive::openReadOnly(a.target);
  std::string text = evolutionReport(archive) + earlyStopSection(archive, a.earlyStopSweep);
  if (const auto validation = evolve::storedValidation(archive)) text += validationSection(*validation);
  std::cout << text;
  if (!a.svg.empty()) {
    writeEvolutionSvg(archive, a.svg);
    std::cout << "evolution plot: " << a.svg << '\n';
  }
  if (!a.html.empty()) {
    writeEvolutionHtml(a.html, archive, evolutionSvg(archive), text);
    std::cout << "HTML report: " << a.html << '\n';
  }
  return 0;
}

int runEvolveExport(const EvolveArgs& a) {
  const evolve::Archive archive = evolve::Archive::openReadOnly(a.target);
  std::map<long long, evolve::CandidateRecord> byId;
  for (auto& c : archive.candidates()) byId[c.id] = c;
  // The validated order first (the seeds left out), then the others by training fitness.
  std::vector<long long> ranked;
  std::map<long long, double> validated;
  if (const auto validation = evolve::storedValidation(archive))
    for (const auto& v : validation->candidates)
      if (!v.seed) ranked.push_back(v.id), validated[v.id] = v.meanGap;
  std::vector<evolve::CandidateRecord> rest;
  for (const auto& [id, c] : byId)
    if (c.fitness && !validated.count(id)) rest.push_back(c);
  std::stable_sort(rest.begin(), rest.end(), [](const auto& x, const auto& y) { return *x.fitness < *y.fitness; });
  for (const auto& c : rest) ranked.push_back(c.id);
  if (ranked.empty()) throw solver::InputError(a.target + ": no evaluated heuristic to export");
  fs::create_directories(a.outDir);
  for (int k = 0; k < std::min<int>(a.top, static_cast<int>(ranked.size())); ++k) {
    const auto& c = byId.at(ranked[k]);
    const auto program = loader::checkSource(c.source, "candidate.rh");
    const fs::path path = fs::path(a.outDir) / ("rank" + std::to_string(k + 1) + "-" + program->program.name + ".rh");
    std::ofstream out(path);
    char fitness[64], validation[96] = "";
    std::snprintf(fitness, sizeof fitness, "%.4f", *c.fitness);
    if (validated.count(c.id))
      std::snprintf(validation, sizeof validation, "; validated mean gap: %.4f %%", validated.at(c.id));
    out << "# Evolved by `ails evolve` (archive " << fs::path(a.target).filename().string() << ", candidate #" << c.id
        << ", generation " << c.generation << ", " << c.op << ")\n# Training fitness (mean gap): " << fitness << " %"
        << validation << "\n";
    std::string description = c.description;
    std::replace(description.begin(), description.end(), '\n', ' ');
    if (!description.empty()) out << "# " << description << '\n';
    out << c.source;
    if (!out) throw solver::InputError(path.string() + ": cannot write");
    std::cout << path.string() << "  " << fitness << " %" << validation << "\n";
  }
  return 0;
}

int runEvolveFidelity(const EvolveArgs& a) {
  std::cout << fidelityReport(evolve::Archive::openReadOnly(a.target), a.others);
  return 0;
}

int runEvolveValidate(const EvolveArgs& a) {
  evolve::Archive archive = evolve::Archive::open(a.target);
  std::cout << validationSection(runValidation(archive, a.validate));
  return 0;
}

}  // namespace ails::app

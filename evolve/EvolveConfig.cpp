#include "evolve/EvolveConfig.h"

#include "evolve/LlmServer.h"
#include "solver/InputError.h"

#include <nlohmann/json.hpp>

namespace ails::evolve {
using nlohmann::json;

const char* earlyStopRuleName(EarlyStopRule rule) { return rule == EarlyStopRule::Paper ? "paper" : "paired-test"; }

std::optional<EarlyStopRule> earlyStopRuleNamed(std::string_view name) {
  if (name == "paper") return EarlyStopRule::Paper;
  if (name == "paired-test") return EarlyStopRule::PairedTest;
  return std::nullopt;
}

std::string toJson(const EvolveConfig& c) {
  json instances = json::array();
  for (const auto& i : c.instances) instances.push_back({{"name", i.name}, {"path", i.path}, {"bks", i.bestKnown}});
  const LlmSettings& l = c.llm;
  json j = {{"population_size", c.populationSize},
            {"generations", c.generations},
            {"offspring_per_operator", c.offspringPerOperator},
            {"operators", c.operators},
            {"parents_shown", c.parentsShown},
            {"parent_selection", c.parentSelection},
            {"diversity_slots", c.diversitySlots},
            {"instances", instances},
            {"seeds", c.seeds},
            {"iterations", c.budget.iterations},
            {"seconds", c.budget.seconds},
            {"fuel", c.budget.fuel},
            {"iterations_per_customer", c.budget.iterationsPerCustomer},
            {"early_stop", c.earlyStop},
            {"early_stop_rule", earlyStopRuleName(c.earlyStopRule)},
            {"early_stop_min_runs", c.earlyStopMinRuns},
            {"early_stop_z", c.earlyStopZ},
            {"early_stop_floor", c.earlyStopFloor},
            {"prescreen_votes", c.prescreenVotes},
            {"prescreen_audit", c.prescreenAudit},
            {"seed", c.seed},
            {"seed_names", c.seedNames},
            {"seed_sources", c.seedSources},
            {"backend", std::string(loader::backendName(c.backend))},
            {"replay_from", c.replayFrom},
            {"offline_generator_version", c.offlineGeneratorVersion},
            {"llm",
             {{"base_url", l.baseUrl},
              {"model", l.model},
              {"api_key_env", l.apiKeyEnv},
              {"temperature", l.temperature},
              {"max_tokens", l.maxTokens},
              {"max_tokens_field", l.maxTokensField},
              {"timeout", l.timeoutSeconds},
              {"retries", l.retries},
              {"backoff", l.backoffSeconds},
              {"concurrency", l.concurrency},
              {"grammar", l.grammar},
              {"server", l.server},
              {"repair_turns", l.repairTurns}}}};
  return j.dump(2);
}

EvolveConfig configFromJson(const std::string& text) {
  try {
    const json j = json::parse(text);
    EvolveConfig c;
    c.populationSize = j.at("population_size");
    c.generations = j.at("generations");
    c.offspringPerOperator = j.at("offspring_per_operator");
    c.operators = j.at("operators").get<std::vector<std::string>>();
    c.parentsShown = j.at("parents_shown");
    c.parentSelection = j.at("parent_selection");
    c.diversitySlots = j.at("diversity_slots");
    for (const auto& i : j.at("instances")) c.instances.push_back({i.at("name"), i.at("path"), i.at("bks")});
    c.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
    c.budget = {j.at("iterations"), j.at("seconds"), j.at("fuel"), j.value("iterations_per_customer", 0.0)};
    c.earlyStop = j.at("early_stop");
    c.earlyStopFloor = j.at("early_stop_floor");
    // Archives from before the paired test used the paper's rule.
    const std::string rule = j.value("early_stop_rule", "paper");
    const std::optional<EarlyStopRule> namedRule = earlyStopRuleNamed(rule);
    if (!namedRule)
      throw solver::InputError("the archive's early-stop rule '" + rule + "' is neither paired-test nor paper");
    c.earlyStopRule = *namedRule;
    c.earlyStopMinRuns = j.value("early_stop_min_runs", c.earlyStopMinRuns);
    c.earlyStopZ = j.value("early_stop_z", c.earlyStopZ);
    c.prescreenVotes = j.at("prescreen_votes");
    c.prescreenAudit = j.at("prescreen_audit");
    c.seed = j.at("seed");
    c.seedNames = j.at("seed_names").get<std::vector<std::string>>();
    c.seedSources = j.at("seed_sources").get<std::vector<std::string>>();
    const std::string backend = j.at("backend");
    const std::optional<loader::Backend> named = loader::backendNamed(backend);
    if (!named) throw solver::InputError("the archive's backend '" + backend + "' is neither jit nor interp");
    c.backend = *named;
    c.replayFrom = j.at("replay_from");
    c.offlineGeneratorVersion = j.value("offline_generator_version", 1);
    const json& l = j.at("llm");
    c.llm.baseUrl = l.at("base_url");
    c.llm.model = l.at("model");
    c.llm.apiKeyEnv = l.at("api_key_env");
    c.llm.temperature = l.at("temperature");
    c.llm.maxTokens = l.at("max_tokens");
    // Archives from before the field could be chosen sent max_tokens.
    c.llm.maxTokensField = l.value("max_tokens_field", "max_tokens");
    c.llm.timeoutSeconds = l.at("timeout");
    c.llm.retries = l.at("retries");
    c.llm.backoffSeconds = l.at("backoff");
    c.llm.concurrency = l.at("concurrency");
    c.llm.grammar = l.at("grammar");
    // Archives from before the server kind was recorded sent vLLM's grammar as guided_grammar.
    if (!l.contains("server") && c.llm.grammar == "vllm") c.llm.grammar = "vllm-guided";
    c.llm.server = l.value("server", llmServerName(guessLlmServer(c.llm.baseUrl, c.llm.grammar)));
    c.llm.repairTurns = l.at("repair_turns");
    return c;
  } catch (const json::exception& e) {
    throw solver::InputError(std::string("the archive's configuration is unreadable: ") + e.what());
  }
}

}  // namespace ails::evolve

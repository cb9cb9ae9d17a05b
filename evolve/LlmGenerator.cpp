#include "evolve/LlmGenerator.h"

#include "evolve/InstanceFacts.h"
#include "evolve/Prompts.h"
#include "solver/InputError.h"

#include <chrono>
#include <mutex>
#include <thread>

namespace ails::evolve {

LlmGenerator::LlmGenerator(const EvolveConfig& config, Archive& archive, OutagePolicy outage)
    : config_(config), archive_(archive), system_(systemPrompt(describeInstances(factsOf(config.instances)))) {
  auto index = [](const std::vector<LlmCallRecord>& calls, std::map<Key, LlmCallRecord>& into) {
    for (const auto& c : calls)
      if (c.error.empty()) into[{c.generation, c.slot, c.purpose, c.turn}] = c;
  };
  if (!config_.replayFrom.empty())
    index(Archive::openReadOnly(config_.replayFrom).llmCalls(), replay_);
  else
    client_.emplace(config_.llm, std::move(outage));
  index(archive_.llmCalls(), recorded_);
  for (const auto& [key, call] : recorded_) tokens_ += call.promptTokens + call.completionTokens;
}

LlmCallRecord LlmGenerator::exchange(const Key& key, const std::vector<ChatMessage>& messages, bool constrained) {
  const auto& [generation, slot, purpose, turn] = key;
  if (auto it = recorded_.find(key); it != recorded_.end()) return it->second;
  LlmCallRecord record;
  record.generation = generation;
  record.slot = slot;
  record.purpose = purpose;
  record.turn = turn;
  if (client_) {
    const nlohmann::json body = client_->requestBody(messages, constrained ? answerGrammar() : "");
    record.request = body.dump();
    const auto start = std::chrono::steady_clock::now();
    try {
      const ChatReply reply = client_->complete(body);
      record.answer = reply.content;
      record.promptTokens = reply.promptTokens;
      record.completionTokens = reply.completionTokens;
      record.finishReason = reply.finishReason;
    } catch (const LlmError& e) {
      record.error = e.what();
    }
    record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } else {
    const auto it = replay_.find(key);
    if (it == replay_.end())
      throw solver::InputError(config_.replayFrom + ": the recorded run has no " + purpose + " answer for generation " +
                               std::to_string(generation) + ", slot " + std::to_string(slot) + ", turn " +
                               std::to_string(turn));
    record = it->second;
  }
  archive_.insertLlmCall(record);
  // A request that failed for good stops the run; --resume continues it.
  if (!record.error.empty()) throw LlmStopped("the LLM request failed: " + record.error);
  tokens_ += record.promptTokens + record.completionTokens;
  return record;
}

GeneratedCandidate LlmGenerator::generate(const GenerationRequest& request) {
  std::vector<ChatMessage> messages{{"system", system_}, {"user", generationPrompt(request)}};
  const bool constrained = config_.llm.grammar != "none";
  GeneratedCandidate result;
  for (int turn = 0; turn <= config_.llm.repairTurns; ++turn) {
    const LlmCallRecord call =
        exchange({request.generation, request.slot, turn == 0 ? "generate" : "repair", turn}, messages, constrained);
    const std::string& answer = call.answer;
    ++result.attempts;
    // Whatever a cut-off answer holds, it is not the answer the model meant to give.
    if (call.finishReason == "length") {
      result.diagnostics = cutOffDiagnostic(config_.llm.maxTokens);
      result.description.clear();  // an earlier turn's, not this answer's
      messages.push_back({"assistant", answer});
      messages.push_back({"user", cutOffPrompt(config_.llm.maxTokens)});
      continue;
    }
    const ParsedAnswer parsed = parseAnswer(answer);
    result.description = parsed.description;
    if (parsed.code.empty()) {
      result.diagnostics = parsed.problem;
    } else {
      dsl::Diagnostics diagnostics;
      const dsl::SourceFile file("answer.rh", parsed.code);
      if (dsl::compileFrontEnd(file, diagnostics)) {
        result.source = parsed.code;
        result.diagnostics.clear();
        return result;
      }
      result.diagnostics = dsl::renderText(file, diagnostics);
    }
    messages.push_back({"assistant", answer});
    messages.push_back({"user", repairPrompt(result.diagnostics)});
  }
  return result;
}

int LlmGenerator::votesFor(const GenerationRequest& request, const std::string& candidate, const ParentInfo& worst,
                           int votes) {
  const std::vector<ChatMessage> messages{{"system", system_}, {"user", votePrompt(candidate, worst)}};
  std::vector<std::string> answers(votes);
  std::vector<std::thread> judges;
  std::exception_ptr failure;
  std::mutex failureMutex;
  for (int k = 0; k < votes; ++k)
    judges.emplace_back([&, k] {
      try {
        answers[k] = exchange({request.generation, request.slot, "vote", k}, messages, false).answer;
      } catch (...) {
        std::lock_guard lock(failureMutex);
        if (!failure) failure = std::current_exception();
      }
    });
  for (auto& j : judges) j.join();
  if (failure) std::rethrow_exception(failure);
  int yes = 0;
  // An answer without a verdict gives the candidate the benefit of the doubt.
  for (const auto& a : answers) yes += parseVerdict(a).value_or(true);
  return yes;
}

}  // namespace ails::evolve

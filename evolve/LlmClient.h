#pragma once
// An OpenAI-compatible chat-completions client on libcurl (hosted APIs, vLLM,
// llama.cpp's server, Ollama): POST {base}/chat/completions, the key from an
// environment variable, a timeout per request, bounded retries with
// exponential backoff that honour Retry-After, a limit on requests in flight,
// the token counts of each response's `usage`, its finish_reason, and, past the retries, waiting
// out an outage (LlmOutage.h).

#include "evolve/EvolveConfig.h"
#include "evolve/LlmOutage.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <memory>
#include <semaphore>
#include <stdexcept>
#include <string>
#include <vector>

namespace ails::evolve {

struct ChatMessage {
  std::string role;  // system, user, assistant
  std::string content;
};

struct ChatReply {
  std::string content;
  long long promptTokens = 0;
  long long completionTokens = 0;
  int attempts = 0;
  std::string finishReason;  // stop; length: cut off at the token limit
};

// A request that failed for good: every retry used up (and an outage that
// lasted the limit), or an answer that retrying cannot change (a 4xx other
// than 408 and 429).
class LlmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class LlmClient {
 public:
  // Reads the key from settings.apiKeyEnv (no key is sent when it is unset or
  // empty). The policy's clock also times the retries' backoff.
  explicit LlmClient(LlmSettings settings, OutagePolicy outage = {});

  // The JSON body for `messages`: the token limit in settings.maxTokensField,
  // and the grammar (when given) in the field settings.grammar names.
  nlohmann::json requestBody(const std::vector<ChatMessage>& messages, const std::string& grammar) const;
  ChatReply complete(const nlohmann::json& body);

  long long tokensUsed() const { return tokens_; }
  // Ends the waits for an endpoint that is down (safe in a signal handler).
  void stopWaiting() { outage_.abandon(); }

 private:
  LlmSettings settings_;
  OutageWatch outage_;
  std::string apiKey_;
  std::counting_semaphore<1024> slots_;
  std::atomic<long long> tokens_{0};
};

}  // namespace ails::evolve

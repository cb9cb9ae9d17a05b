#pragma once
// An OpenAI-compatible chat-completions client on libcurl (hosted APIs, vLLM,
// llama.cpp's server, Ollama): POST {base}/chat/completions, the key from an
// environment variable, a timeout per request, bounded retries with
// exponential backoff that honour Retry-After, a limit on requests in flight,
// and the token counts of each response's `usage`.

#include "evolve/EvolveConfig.h"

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
};

// A request that failed for good: every retry used up, or an answer that
// retrying cannot change (400, 401, 403, 404).
class LlmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class LlmClient {
 public:
  // Reads the key from settings.apiKeyEnv (no key is sent when it is unset or empty).
  explicit LlmClient(LlmSettings settings);

  // The JSON body for `messages` (with the grammar when the settings ask for one).
  nlohmann::json requestBody(const std::vector<ChatMessage>& messages, const std::string& grammar) const;
  ChatReply complete(const nlohmann::json& body);

  long long tokensUsed() const { return tokens_; }

 private:
  LlmSettings settings_;
  std::string apiKey_;
  std::counting_semaphore<1024> slots_;
  std::atomic<long long> tokens_{0};
};

}  // namespace ails::evolve

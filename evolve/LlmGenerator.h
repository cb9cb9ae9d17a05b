#pragma once
// Candidates from an LLM: the paper's prompt (task + parents + operator +
// format) sent to an OpenAI-compatible endpoint, the answer parsed, and an
// answer that does not check, or was cut off at the token limit
// (finish_reason "length"), sent back with what is wrong for a bounded number
// of repair turns. Also the pre-screen vote (Vote-n). Every exchange
// is recorded in the archive under (generation, slot, purpose, turn); a
// resumed run reuses the answers it already has, and a replay takes every
// answer from a recorded run, so it needs no LLM and reproduces the run.

#include "evolve/Archive.h"
#include "evolve/Evolution.h"
#include "evolve/LlmClient.h"
#include "solver/InputError.h"

#include <atomic>
#include <map>
#include <optional>
#include <tuple>

namespace ails::evolve {

// A request that failed for good (LlmError): the run stops, and --resume
// continues it with every answer so far.
class LlmStopped : public solver::InputError {
 public:
  using solver::InputError::InputError;
};

class LlmGenerator : public Generator, public Prescreener {
 public:
  // `outage`: how a live run waits for an endpoint that is down (a replay calls none).
  LlmGenerator(const EvolveConfig& config, Archive& archive, OutagePolicy outage = {});

  GeneratedCandidate generate(const GenerationRequest& request) override;
  int concurrency() const override { return config_.llm.concurrency; }
  int votesFor(const GenerationRequest& request, const std::string& candidate, const ParentInfo& worst,
               int votes) override;
  long long tokensUsed() const { return tokens_; }
  // Ends the waits for an endpoint that is down (safe in a signal handler).
  void stopWaiting() {
    if (client_) client_->stopWaiting();
  }

 private:
  using Key = std::tuple<int, int, std::string, int>;  // generation, slot, purpose, turn
  LlmCallRecord exchange(const Key& key, const std::vector<ChatMessage>& messages, bool constrained);

  EvolveConfig config_;
  Archive& archive_;
  std::string system_;  // the system prompt, with the training instances' facts
  std::optional<LlmClient> client_;
  std::map<Key, LlmCallRecord> replay_;    // answers of the run being replayed
  std::map<Key, LlmCallRecord> recorded_;  // answers this archive already holds
  std::atomic<long long> tokens_{0};
};

}  // namespace ails::evolve

#pragma once
// Where new heuristics come from: the offline generator, an LLM, or a
// recorded run. Each request is identified by (generation, slot) so that a
// resumed or replayed run asks for, and gets, the same thing.

#include "dsl/Frontend.h"
#include "evolve/Operators.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ails::evolve {

struct ParentInfo {
  long long id = 0;
  std::shared_ptr<const dsl::CheckedProgram> program;
  std::string description;
  std::optional<double> fitness;  // mean gap %; none for a seed not yet evaluated
};

struct GenerationRequest {
  int generation = 0;
  int slot = 0;
  Operator op = Operator::O1;
  std::vector<ParentInfo> parents;
  std::uint64_t seed = 0;  // for the offline generator's choices
};

struct GeneratedCandidate {
  std::string source;  // empty when no valid program came out
  std::string description;
  std::string diagnostics;  // the last check errors, when no valid program came out
  int attempts = 0;         // programs produced, counting the rejected ones
};

class Generator {
 public:
  virtual ~Generator() = default;
  virtual GeneratedCandidate generate(const GenerationRequest& request) = 0;
  // How many requests may run at once.
  virtual int concurrency() const { return 1; }
};

}  // namespace ails::evolve

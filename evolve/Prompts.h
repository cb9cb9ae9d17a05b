#pragma once
// The LLM's side of evolution: requests built from prompts/*.md (built in),
// and the parsing of answers (a description in braces, then the code in a
// fenced block; a vote ends with "VERDICT: YES" or "VERDICT: NO").

#include "evolve/Generator.h"

#include <map>
#include <optional>
#include <string>

namespace ails::evolve {

const std::map<std::string, std::string>& promptTexts();  // by file stem, plus "gbnf"

// The task with the language reference, then `instances` (InstanceFacts.h: what the training
// instances are like; empty for none).
std::string systemPrompt(const std::string& instances = {});
std::string generationPrompt(const GenerationRequest& request);
std::string repairPrompt(const std::string& diagnostics);
// For an answer cut off at `maxTokens` (finish_reason "length"): what the
// candidate's diagnostics say, and the repair turn that asks for a shorter, complete answer.
std::string cutOffDiagnostic(int maxTokens);
std::string cutOffPrompt(int maxTokens);
std::string votePrompt(const std::string& candidate, const ParentInfo& worst);

struct ParsedAnswer {
  std::string description;
  std::string code;     // empty when the answer has no code
  std::string problem;  // why no code was found
};
ParsedAnswer parseAnswer(const std::string& answer);
std::optional<bool> parseVerdict(const std::string& answer);

// grammar/rh.gbnf wrapped so that the whole answer has the asked-for form.
std::string answerGrammar();

}  // namespace ails::evolve

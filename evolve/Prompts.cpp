#include "evolve/Prompts.h"

#include "dsl/Reference.h"

#include <cstdio>
#include <regex>

namespace ails::evolve {
namespace {

std::string text(const std::string& name) { return promptTexts().at(name); }

std::string fill(std::string pattern, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values) {
    const std::string mark = "{{" + key + "}}";
    for (std::size_t at = pattern.find(mark); at != std::string::npos; at = pattern.find(mark, at + value.size()))
      pattern.replace(at, mark.size(), value);
  }
  return pattern;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string fitnessText(std::optional<double> f) {
  if (!f) return "not evaluated yet";
  char buf[64];
  std::snprintf(buf, sizeof buf, "mean gap %.3f %% over the training runs", *f);
  return buf;
}

}  // namespace

std::string systemPrompt(const std::string& instances) {
  return fill(text("task"), {{"reference", dsl::languageReference()}, {"instances", instances}});
}

std::string generationPrompt(const GenerationRequest& request) {
  std::string out;
  if (!request.parents.empty()) {
    out += fill(text("parents"), {{"count", std::to_string(request.parents.size())}}) + "\n";
    for (std::size_t i = 0; i < request.parents.size(); ++i) {
      const ParentInfo& p = request.parents[i];
      out += fill(text("parent"), {{"number", std::to_string(i + 1)},
                                   {"fitness", fitnessText(p.fitness)},
                                   {"description", p.description},
                                   {"code", trim(p.program->canonical)}}) +
             "\n";
    }
  }
  out += text(operatorName(request.op)) + "\n" + text("format");
  return out;
}

std::string repairPrompt(const std::string& diagnostics) {
  return fill(text("repair"), {{"diagnostics", trim(diagnostics)}});
}

std::string cutOffDiagnostic(int maxTokens) {
  return "the answer was cut off at the limit of " + std::to_string(maxTokens) + " tokens (finish_reason: length)";
}

std::string cutOffPrompt(int maxTokens) { return fill(text("cutoff"), {{"max_tokens", std::to_string(maxTokens)}}); }

std::string votePrompt(const std::string& candidate, const ParentInfo& worst) {
  return fill(text("vote"), {{"worst_fitness", fitnessText(worst.fitness)},
                             {"worst", trim(worst.program->canonical)},
                             {"candidate", trim(candidate)}});
}

ParsedAnswer parseAnswer(const std::string& answer) {
  ParsedAnswer parsed;
  // The first fenced block; its info string (rh, or anything) is ignored.
  const std::size_t open = answer.find("```");
  std::size_t codeStart = std::string::npos, codeEnd = std::string::npos;
  if (open != std::string::npos) {
    codeStart = answer.find('\n', open);
    if (codeStart != std::string::npos) {
      ++codeStart;
      codeEnd = answer.find("```", codeStart);
      if (codeEnd == std::string::npos) codeEnd = answer.size();  // an answer cut off by the token limit
      parsed.code = answer.substr(codeStart, codeEnd - codeStart);
    }
  } else if (const std::size_t ruin = answer.find("ruin "); ruin != std::string::npos) {
    parsed.code = answer.substr(ruin);  // bare code, as some models answer
    codeStart = ruin;
  }
  if (trim(parsed.code).empty()) {
    parsed.code.clear();
    parsed.problem = "the answer has no code block";
  }
  // The description: the first {...} outside the code, else the prose before it.
  const std::string before = answer.substr(0, std::min(open == std::string::npos ? codeStart : open, answer.size()));
  const std::size_t brace = before.find('{');
  const std::size_t close = brace == std::string::npos ? std::string::npos : before.find('}', brace);
  parsed.description = trim(close != std::string::npos ? before.substr(brace + 1, close - brace - 1) : before);
  for (char& c : parsed.description)
    if (c == '\n' || c == '\r') c = ' ';
  return parsed;
}

std::optional<bool> parseVerdict(const std::string& answer) {
  static const std::regex verdict(R"(VERDICT:\s*(YES|NO))", std::regex::icase);
  std::optional<bool> last;
  for (auto it = std::sregex_iterator(answer.begin(), answer.end(), verdict); it != std::sregex_iterator(); ++it) {
    const std::string word = (*it)[1];
    last = word[0] == 'Y' || word[0] == 'y';
  }
  return last;
}

std::string answerGrammar() {
  std::string gbnf = text("gbnf");
  // rh.gbnf's start rule becomes a rule of the answer grammar.
  const std::size_t root = gbnf.find("\nroot ");
  if (root != std::string::npos) gbnf.replace(root, 6, "\nprogram ");
  return "root ::= \"{\" [^{}\\n]+ \"}\\n```rh\\n\" program \"\\n```\"\n" + gbnf;
}

}  // namespace ails::evolve

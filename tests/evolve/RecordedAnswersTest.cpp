// The answers a real LLM gave to a fixed set of `ails evolve` prompts
// (tests/evolve/llm_answers/, README there): each must still parse as an
// answer and check as it did when it was recorded, so that a change of the
// language or of the answer format that breaks what an LLM writes is seen.

#include "dsl/Diagnostics.h"
#include "dsl/Frontend.h"
#include "evolve/Prompts.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace ails::test {
namespace {

const std::string kFolder = std::string(AILS_SOURCE_DIR) + "/tests/evolve/llm_answers/";
// The recorded runs: live (before the built-ins and helpers of issue 13), lang13 (after).
const char* const kSets[] = {"live/", "lang13/"};

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct RecordedAnswer {
  std::string name, op, result;  // name: the file stem with its set's folder
};

std::vector<RecordedAnswer> recordedAnswers(const std::string& set) {
  std::istringstream table(readFile(kFolder + set + "answers.tsv"));
  std::string line;
  std::getline(table, line);  // the header
  std::vector<RecordedAnswer> answers;
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    RecordedAnswer a;
    std::string generation, slot;
    std::getline(fields, a.name, '\t');
    std::getline(fields, a.op, '\t');
    std::getline(fields, generation, '\t');
    std::getline(fields, slot, '\t');
    std::getline(fields, a.result, '\t');
    a.name = set + a.name;
    answers.push_back(a);
  }
  return answers;
}

TEST(RecordedAnswers, AtLeastTwentyPromptsCoverEveryOperator) {
  EXPECT_GE(recordedAnswers("live/").size(), 20u);
  for (const std::string set : kSets) {
    std::set<std::string> operators;
    for (const auto& a : recordedAnswers(set)) operators.insert(a.op);
    EXPECT_EQ(operators, (std::set<std::string>{"O1", "O2", "O3", "O4"})) << set;
  }
}

TEST(RecordedAnswers, EachRequestIsAChatRequestWithTheTaskAndThePrompt) {
  for (const std::string set : kSets)
    for (const auto& a : recordedAnswers(set)) {
      const auto request = nlohmann::json::parse(readFile(kFolder + a.name + ".request.json"));
      ASSERT_TRUE(request.contains("messages")) << a.name;
      const auto& messages = request["messages"];
      ASSERT_EQ(messages.size(), 2u) << a.name;
      EXPECT_EQ(messages[0]["role"], "system") << a.name;
      EXPECT_EQ(messages[1]["role"], "user") << a.name;
    }
}

TEST(RecordedAnswers, EachAnswerChecksAsWhenItWasRecorded) {
  int checked = 0;
  for (const std::string set : kSets)
    for (const auto& a : recordedAnswers(set)) {
      const evolve::ParsedAnswer parsed = evolve::parseAnswer(readFile(kFolder + a.name + ".answer.md"));
      ASSERT_FALSE(parsed.code.empty()) << a.name << ": " << parsed.problem;
      EXPECT_FALSE(parsed.description.empty()) << a.name;
      dsl::Diagnostics diagnostics;
      const dsl::SourceFile file(a.name + ".rh", parsed.code);
      const bool checks = dsl::compileFrontEnd(file, diagnostics) != nullptr;
      EXPECT_EQ(checks ? "checks" : "rejected", a.result) << dsl::renderText(file, diagnostics);
      checked += checks;
    }
  EXPECT_GT(checked, 0);
}

// Lines of code: not blank, not a comment.
int codeLines(const std::string& text) {
  std::istringstream lines(text);
  int count = 0;
  for (std::string line; std::getline(lines, line);) {
    const auto first = line.find_first_not_of(" \t");
    count += first != std::string::npos && line[first] != '#';
  }
  return count;
}

// g0-s6-O1's rewrite draws its fallback with random_unselected(), which draws
// differently from the loop it replaces; the fallback is taken only when every
// neighbour of the chosen base is selected, which these states never reach.
const char* const kRewrites[] = {"g0-s8-O1", "g1-s2-O2", "g0-s6-O1"};

// Three recorded answers rewritten with the built-ins and helper functions added
// since (rewritten/): shorter, and selecting what the LLM's code selects where the meaning is the same.
TEST(RecordedAnswers, RewrittenWithTheNewBuiltinsAndHelpersTheyAreShorterAndSelectTheSame) {
  const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  for (const std::string name : kRewrites) {
    const std::string original = evolve::parseAnswer(readFile(kFolder + "live/" + name + ".answer.md")).code;
    const std::string rewritten = readFile(kFolder + "rewritten/" + name + ".rh");
    EXPECT_LT(codeLines(rewritten), codeLines(original)) << name;
    std::string errors;
    const auto before = compileText(original, &errors);
    const auto after = compileText(rewritten, &errors);
    ASSERT_TRUE(before && after) << name << errors;
    EXPECT_FALSE(after->program.helpers.empty()) << name;
    for (const auto backend : {loader::Backend::Interpreter, loader::Backend::Jit}) {
      if (backend == loader::Backend::Jit && !loader::jitAvailable()) continue;
      for (int omega : {5, 15, 30, 60})
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
          const RunRecord a = runOn(before, backend, state, omega, seed, dsl::kDefaultFuel);
          const RunRecord b = runOn(after, backend, state, omega, seed, dsl::kDefaultFuel);
          ASSERT_EQ(b.status, dsl::RuntimeStatus::Ok) << name << " " << describe(b);
          EXPECT_EQ(static_cast<int>(b.selection.size()), omega) << name;
          EXPECT_EQ(a.selection, b.selection) << name << " omega " << omega << " seed " << seed;
          EXPECT_EQ(a.randomAfter, b.randomAfter) << name;
        }
    }
  }
}

}  // namespace
}  // namespace ails::test

// The answers a real LLM gave to a fixed set of `ails evolve` prompts
// (tests/evolve/llm_answers/, README there): each must still parse as an
// answer and check as it did when it was recorded, so that a change of the
// language or of the answer format that breaks what an LLM writes is seen.

#include "dsl/Diagnostics.h"
#include "dsl/Frontend.h"
#include "evolve/Prompts.h"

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

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct RecordedAnswer {
  std::string name, op, result;
};

std::vector<RecordedAnswer> recordedAnswers() {
  std::istringstream table(readFile(kFolder + "answers.tsv"));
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
    answers.push_back(a);
  }
  return answers;
}

TEST(RecordedAnswers, AtLeastTwentyPromptsCoverEveryOperator) {
  const auto answers = recordedAnswers();
  EXPECT_GE(answers.size(), 20u);
  std::set<std::string> operators;
  for (const auto& a : answers) operators.insert(a.op);
  EXPECT_EQ(operators, (std::set<std::string>{"O1", "O2", "O3", "O4"}));
}

TEST(RecordedAnswers, EachRequestIsAChatRequestWithTheTaskAndThePrompt) {
  for (const auto& a : recordedAnswers()) {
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
  for (const auto& a : recordedAnswers()) {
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

}  // namespace
}  // namespace ails::test

// Prompt construction and answer parsing.

#include "evolve/InstanceFacts.h"
#include "evolve/Prompts.h"
#include "tests/dsl/DslTestSupport.h"
#include "tests/dsl/GbnfRecognizer.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace evolve;

TEST(Prompts, TheSystemPromptCarriesTheCheckersReference) {
  const std::string system = systemPrompt();
  EXPECT_NE(system.find("select_best(k: int)"), std::string::npos);
  EXPECT_NE(system.find("R1: loop budget exhausted"), std::string::npos);
  EXPECT_EQ(system.find("{{"), std::string::npos);
}

TEST(Prompts, AGenerationPromptShowsParentsOperatorAndFormat) {
  GenerationRequest r;
  r.op = Operator::O2;
  auto parent = compileText("ruin p() {\n    select(random_customer())\n}\n");
  r.parents.push_back({7, parent, "takes one random customer", 0.4567});
  const std::string prompt = generationPrompt(r);
  EXPECT_NE(prompt.find("0.457"), std::string::npos);
  EXPECT_NE(prompt.find("takes one random customer"), std::string::npos);
  EXPECT_NE(prompt.find("select(random_customer())"), std::string::npos);
  EXPECT_NE(prompt.find("motivated by them"), std::string::npos);
  EXPECT_NE(prompt.find("```rh"), std::string::npos);
  EXPECT_EQ(prompt.find("{{"), std::string::npos);
}

TEST(Prompts, ParsesDescriptionThenFencedCode) {
  const auto p =
      parseAnswer("{Removes a random customer.}\n\n```rh\nruin a() {\n    select(random_customer())\n}\n```\nextra");
  EXPECT_EQ(p.description, "Removes a random customer.");
  EXPECT_EQ(p.code, "ruin a() {\n    select(random_customer())\n}\n");
  EXPECT_TRUE(p.problem.empty());
}

TEST(Prompts, ParsesBareCodeAndCutOffBlocks) {
  EXPECT_EQ(parseAnswer("ruin a() {\n}\n").code, "ruin a() {\n}\n");
  EXPECT_EQ(parseAnswer("{d}\n```\nruin a() {\n").code, "ruin a() {\n");
  const auto none = parseAnswer("I cannot help with that.");
  EXPECT_TRUE(none.code.empty());
  EXPECT_FALSE(none.problem.empty());
}

TEST(Prompts, ReadsTheLastVerdict) {
  EXPECT_EQ(parseVerdict("Thinking... VERDICT: NO\nOn reflection\nVERDICT: YES"), true);
  EXPECT_EQ(parseVerdict("verdict: no"), false);
  EXPECT_FALSE(parseVerdict("maybe").has_value());
}

TEST(Prompts, TheAnswerGrammarAcceptsAnAnswerInTheAskedForm) {
  const std::string grammar = answerGrammar();
  const std::string answer = "{Takes one customer.}\n```rh\nruin a() {\n    select(random_customer())\n}\n```";
  EXPECT_TRUE(GbnfGrammar(grammar).accepts(answer)) << grammar.substr(0, 200);
  EXPECT_FALSE(GbnfGrammar(grammar).accepts("ruin a() {\n}\n"));
}

}  // namespace
}  // namespace ails::test

namespace ails::test {
namespace {

TEST(Prompts, TheSystemPromptDescribesTheTrainingInstances) {
  const std::vector<evolve::TrainingInstance> training = {{"X-n101-k25", instancePath("X-n101-k25.vrp"), 27591}};
  const auto facts = evolve::factsOf(training);
  ASSERT_EQ(facts.size(), 1u);
  EXPECT_EQ(facts[0].customers, 100);
  EXPECT_EQ(facts[0].neighbours, 99);  // the lists keep 100, but there are only 99 other customers
  EXPECT_EQ(facts[0].fewestRoutes, 25);
  const std::string system = evolve::systemPrompt(evolve::describeInstances(facts));
  EXPECT_NE(system.find("| X-n101-k25 | 100 | 99 | 25 |"), std::string::npos) << system;
  EXPECT_NE(system.find("omega is at least 1 and at most n - 2"), std::string::npos);
  EXPECT_EQ(system.find("{{"), std::string::npos);
}

}  // namespace
}  // namespace ails::test

// The LLM generator against a server on loopback: an answer cut off at the
// token limit (finish_reason "length") is a failed answer that gets a repair
// turn asking for a shorter, complete one, and the archive records why.

#include "evolve/LlmGenerator.h"
#include "tests/evolve/EvolveTestSupport.h"
#include "tests/evolve/LoopbackServer.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace ails::test {
namespace {

using namespace evolve;

const char* kValidAnswer =
    "{Takes the nearest customers of random centres.}\n```rh\nruin centres(run: int = 3) {\n"
    "    let target = min(omega, num_customers())\n    while count() < target {\n"
    "        let centre = random_customer()\n        select(centre)\n        let taken = 0\n"
    "        for c in neighbours(centre) {\n            if taken >= run or count() >= target {\n"
    "                break\n            }\n            if select(c) {\n                taken += 1\n"
    "            }\n        }\n    }\n}\n```\n";

EvolveConfig configFor(const LoopbackServer& server) {
  EvolveConfig c;
  c.instances.push_back({"X-n101-k25", std::string(AILS_INSTANCES_DIR) + "/X-n101-k25.vrp", 27591});
  c.llm.baseUrl = server.baseUrl();
  c.llm.maxTokens = 64;
  c.llm.repairTurns = 1;
  c.llm.retries = 0;
  return c;
}

TEST(LlmGenerator, ACutOffAnswerGetsARepairTurn) {
  LoopbackServer server;
  // The first answer holds a whole program, yet it was cut off: it must not be taken.
  server.enqueue({200, chatReply(kValidAnswer, 10, 64, "length"), {}, 0});
  server.enqueue({200, chatReply(kValidAnswer), {}, 0});
  const EvolveConfig config = configFor(server);
  Archive archive = Archive::create(freshPath("cut-off.sqlite"), toJson(config));
  LlmGenerator llm(config, archive);
  const GeneratedCandidate candidate = llm.generate({1, 0, Operator::O1, {}, 1});
  EXPECT_EQ(candidate.attempts, 2);
  EXPECT_FALSE(candidate.source.empty());
  ASSERT_EQ(server.requestCount(), 2);
  const auto repair = nlohmann::json::parse(server.requests()[1]);
  const std::string lastUser = repair["messages"].back()["content"];
  EXPECT_NE(lastUser.find("cut off"), std::string::npos) << lastUser;
  EXPECT_NE(lastUser.find("64 tokens"), std::string::npos) << lastUser;
  const auto calls = archive.llmCalls();
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(calls[0].finishReason, "length");
  EXPECT_EQ(calls[1].purpose, "repair");
  EXPECT_EQ(calls[1].finishReason, "stop");
}

TEST(LlmGenerator, ACutOffLastTurnLeavesNoCandidateAndSaysWhy) {
  LoopbackServer server;
  for (int i = 0; i < 2; ++i) server.enqueue({200, chatReply(kValidAnswer, 10, 64, "length"), {}, 0});
  const EvolveConfig config = configFor(server);
  Archive archive = Archive::create(freshPath("cut-off-twice.sqlite"), toJson(config));
  LlmGenerator llm(config, archive);
  const GeneratedCandidate candidate = llm.generate({1, 0, Operator::O1, {}, 1});
  EXPECT_EQ(candidate.attempts, 2);
  EXPECT_TRUE(candidate.source.empty());
  EXPECT_NE(candidate.diagnostics.find("cut off at the limit of 64 tokens"), std::string::npos)
      << candidate.diagnostics;
}

}  // namespace
}  // namespace ails::test

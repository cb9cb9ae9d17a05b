// The chat-completions client against a real HTTP server on loopback.

#include "evolve/LlmClient.h"
#include "tests/evolve/LoopbackServer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>

namespace ails::test {
namespace {

using namespace evolve;

LlmSettings settingsFor(const LoopbackServer& server) {
  LlmSettings s;
  s.baseUrl = server.baseUrl();
  s.model = "test-model";
  s.apiKeyEnv = "AILS_TEST_LLM_KEY";
  s.timeoutSeconds = 5;
  s.retries = 3;
  s.backoffSeconds = 0.05;
  return s;
}

nlohmann::json simpleBody(const LlmClient& client) { return client.requestBody({{"user", "hello"}}, ""); }

TEST(LlmClient, ReturnsTheAnswerAndCountsTokens) {
  LoopbackServer server;
  server.enqueue({200, chatReply("an answer", 11, 22), {}, 0});
  ::setenv("AILS_TEST_LLM_KEY", "secret-key", 1);
  LlmClient client(settingsFor(server));
  const ChatReply reply = client.complete(simpleBody(client));
  EXPECT_EQ(reply.content, "an answer");
  EXPECT_EQ(reply.promptTokens, 11);
  EXPECT_EQ(reply.completionTokens, 22);
  EXPECT_EQ(client.tokensUsed(), 33);
  ASSERT_EQ(server.requestCount(), 1);
  const auto sent = nlohmann::json::parse(server.requests()[0]);
  EXPECT_EQ(sent["model"], "test-model");
  EXPECT_EQ(sent["messages"][0]["content"], "hello");
  ::unsetenv("AILS_TEST_LLM_KEY");
}

TEST(LlmClient, RetriesAServerError) {
  LoopbackServer server;
  server.enqueue({500, R"({"error":"boom"})", {}, 0});
  server.enqueue({503, "unavailable", {}, 0});
  server.enqueue({200, chatReply("after two failures"), {}, 0});
  LlmClient client(settingsFor(server));
  const ChatReply reply = client.complete(simpleBody(client));
  EXPECT_EQ(reply.content, "after two failures");
  EXPECT_EQ(reply.attempts, 3);
  EXPECT_EQ(server.requestCount(), 3);
}

TEST(LlmClient, HonoursRetryAfterOn429) {
  LoopbackServer server;
  server.enqueue({429, R"({"error":"rate limited"})", {"Retry-After: 1"}, 0});
  server.enqueue({200, chatReply("waited"), {}, 0});
  LlmClient client(settingsFor(server));  // backoff alone would wait 0.05 s
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(client.complete(simpleBody(client)).content, "waited");
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(waited, 0.95);
  EXPECT_EQ(server.requestCount(), 2);
}

TEST(LlmClient, RetriesMalformedJsonAndAnswersWithoutChoices) {
  LoopbackServer server;
  server.enqueue({200, "{not json", {}, 0});
  server.enqueue({200, R"({"object":"chat.completion"})", {}, 0});
  server.enqueue({200, chatReply("well formed"), {}, 0});
  LlmClient client(settingsFor(server));
  EXPECT_EQ(client.complete(simpleBody(client)).content, "well formed");
  EXPECT_EQ(server.requestCount(), 3);
}

TEST(LlmClient, TimesOutASlowReplyAndRetries) {
  LoopbackServer server;
  server.enqueue({200, chatReply("too late"), {}, 1500});
  server.enqueue({200, chatReply("in time"), {}, 0});
  LlmSettings s = settingsFor(server);
  s.timeoutSeconds = 0.5;
  LlmClient client(s);
  EXPECT_EQ(client.complete(simpleBody(client)).content, "in time");
}

TEST(LlmClient, GivesUpAfterTheRetriesWithTheLastProblem) {
  LoopbackServer server;
  for (int i = 0; i < 4; ++i) server.enqueue({502, "bad gateway", {}, 0});
  LlmClient client(settingsFor(server));
  try {
    client.complete(simpleBody(client));
    FAIL() << "expected LlmError";
  } catch (const LlmError& e) {
    EXPECT_NE(std::string(e.what()).find("HTTP 502"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("4 attempts"), std::string::npos) << e.what();
  }
  EXPECT_EQ(server.requestCount(), 4);
}

TEST(LlmClient, DoesNotRetryAnAuthenticationError) {
  LoopbackServer server;
  server.enqueue({401, R"({"error":"invalid key"})", {}, 0});
  LlmClient client(settingsFor(server));
  EXPECT_THROW(client.complete(simpleBody(client)), LlmError);
  EXPECT_EQ(server.requestCount(), 1);
}

TEST(LlmClient, ReportsARefusedConnection) {
  std::string url;
  {
    LoopbackServer server;
    url = server.baseUrl();
  }  // closed: nothing listens there now
  LlmSettings s;
  s.baseUrl = url;
  s.retries = 1;
  s.backoffSeconds = 0.01;
  LlmClient client(s);
  EXPECT_THROW(client.complete(simpleBody(client)), LlmError);
}

// The body a server of each kind receives, captured on loopback.
nlohmann::json sentBody(LlmSettings s, const std::string& grammar) {
  LoopbackServer server;
  server.enqueue({200, chatReply("ok"), {}, 0});
  s.baseUrl = server.baseUrl();
  LlmClient client(s);
  client.complete(client.requestBody({{"user", "x"}}, grammar));
  const auto received = server.received();
  EXPECT_EQ(received.size(), 1u);
  EXPECT_EQ(received.at(0).target, "/v1/chat/completions");
  return nlohmann::json::parse(received.at(0).body);
}

const std::string kGrammar = "root ::= \"a\"";

TEST(LlmClient, SendsVllmItsStructuredOutputsGrammar) {
  LlmSettings s;
  s.grammar = "vllm";
  const auto body = sentBody(s, kGrammar);
  EXPECT_EQ(body["structured_outputs"], nlohmann::json({{"grammar", kGrammar}})) << body.dump();
  EXPECT_FALSE(body.contains("guided_grammar"));
  EXPECT_FALSE(body.contains("grammar"));
  EXPECT_EQ(body["max_completion_tokens"], 2048);
  EXPECT_FALSE(body.contains("max_tokens"));
}

TEST(LlmClient, SendsAVllmBefore012ItsGuidedGrammar) {
  LlmSettings s;
  s.grammar = "vllm-guided";
  const auto body = sentBody(s, kGrammar);
  EXPECT_EQ(body["guided_grammar"], kGrammar);
  EXPECT_FALSE(body.contains("structured_outputs"));
}

TEST(LlmClient, SendsLlamaCppItsGrammarAndMaxTokens) {
  LlmSettings s;
  s.grammar = "llama";
  s.maxTokensField = "max_tokens";
  s.maxTokens = 777;
  const auto body = sentBody(s, kGrammar);
  EXPECT_EQ(body["grammar"], kGrammar);
  EXPECT_EQ(body["max_tokens"], 777);
  EXPECT_FALSE(body.contains("max_completion_tokens"));
  EXPECT_FALSE(body.contains("structured_outputs"));
}

TEST(LlmClient, SendsOpenAiNoGrammarAndMaxCompletionTokens) {
  LlmSettings s;  // the defaults: no grammar, max_completion_tokens
  const auto body = sentBody(s, "");
  EXPECT_EQ(body["max_completion_tokens"], 2048);
  for (const char* absent : {"max_tokens", "grammar", "structured_outputs", "guided_grammar"})
    EXPECT_FALSE(body.contains(absent)) << absent << " in " << body.dump();
}

TEST(LlmClient, ARefusedTokenFieldSaysWhichFieldToUseInstead) {
  LoopbackServer server;
  server.enqueue({400,
                  R"({"error":{"message":"Unsupported parameter: 'max_tokens' is not supported with this model. Use )"
                  R"('max_completion_tokens' instead.","type":"invalid_request_error","param":"max_tokens"}})",
                  {},
                  0});
  LlmSettings s = settingsFor(server);
  s.maxTokensField = "max_tokens";
  LlmClient client(s);
  try {
    client.complete(simpleBody(client));
    FAIL() << "expected LlmError";
  } catch (const LlmError& e) {
    EXPECT_NE(std::string(e.what()).find("HTTP 400"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("try --llm-max-tokens-field max_completion_tokens"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(server.requestCount(), 1);
}

TEST(LlmClient, ReadsTheFinishReason) {
  LoopbackServer server;
  server.enqueue({200, chatReply("{Cut", 10, 2048, "length"), {}, 0});
  LlmClient client(settingsFor(server));
  EXPECT_EQ(client.complete(simpleBody(client)).finishReason, "length");
}

}  // namespace
}  // namespace ails::test

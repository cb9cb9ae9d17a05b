// The file-backed endpoint: a request becomes files, an answer file becomes the reply.

#include "tests/evolve/FileAnswerer.h"

#include "evolve/LlmClient.h"
#include "tests/evolve/EvolveTestSupport.h"
#include "tests/evolve/LoopbackServer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace ails::test {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

evolve::LlmSettings settingsFor(const LoopbackServer& server, double timeout) {
  evolve::LlmSettings s;
  s.baseUrl = server.baseUrl();
  s.apiKeyEnv = "AILS_TEST_LLM_KEY";
  s.timeoutSeconds = timeout;
  s.retries = 0;
  return s;
}

TEST(FileAnswerer, WritesTheRequestAndRepliesWithTheAnswerFile) {
  const std::string dir = freshPath("file-answerer");
  FileAnswerer answerer(dir, 20);
  LoopbackServer server;
  server.setResponder([&](const std::string& body) { return answerer.answer(body); });
  // The other side: waits for the request, checks it reads as text, answers.
  std::thread model([&] {
    const fs::path request = fs::path(dir) / "request-1.md";
    while (!fs::exists(request)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_NE(readAll(request).find("## user\n\nwrite a heuristic"), std::string::npos);
    std::ofstream(fs::path(dir) / "answer.tmp") << "{a description}\n```\nruin r() {}\n```\n";
    fs::rename(fs::path(dir) / "answer.tmp", fs::path(dir) / "answer-1.md");
  });
  evolve::LlmClient client(settingsFor(server, 20));
  const evolve::ChatReply reply = client.complete(client.requestBody({{"user", "write a heuristic"}}, ""));
  model.join();
  EXPECT_EQ(reply.content, "{a description}\n```\nruin r() {}\n```\n");
  EXPECT_EQ(reply.completionTokens, (reply.content.size() + 3) / 4);
  EXPECT_EQ(reply.promptTokens, (std::string("write a heuristic").size() + 3) / 4);
  EXPECT_TRUE(fs::exists(fs::path(dir) / "request-1.json"));
}

TEST(FileAnswerer, AnswersAGatewayTimeoutWhenNoFileComes) {
  FileAnswerer answerer(freshPath("file-answerer-late"), 0.3, 7);
  const CannedResponse response = answerer.answer(R"({"messages":[{"role":"user","content":"x"}]})");
  EXPECT_EQ(response.status, 504);
  EXPECT_NE(response.body.find("request 7"), std::string::npos);
}

TEST(FileAnswerer, RendersEachMessageUnderItsRole) {
  EXPECT_EQ(renderMessages(R"({"messages":[{"role":"system","content":"s"},{"role":"user","content":"u"}]})"),
            "## system\n\ns\n\n## user\n\nu\n\n");
}

}  // namespace
}  // namespace ails::test

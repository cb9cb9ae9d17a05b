// `ails evolve` as a process against a chat-completions server on loopback:
// the request each server kind gets (captured: path, headers, body), the
// endpoint and key from OPENAI_BASE_URL and OPENAI_API_KEY with the flags
// taking precedence, and the warning for a grammar the server ignores.

#include "tests/evolve/EvolveTestSupport.h"
#include "tests/evolve/LoopbackServer.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace ails::test {
namespace {

struct Outcome {
  int exitCode = -1;
  std::string err;
};

// Runs ails with `args`, the environment changed by `env` (nullopt: unset).
Outcome runAils(const std::vector<std::string>& args, const std::map<std::string, std::optional<std::string>>& env) {
  const std::string errPath = freshPath("ails-stderr.txt");
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (const auto& [name, value] : env) value ? ::setenv(name.c_str(), value->c_str(), 1) : ::unsetenv(name.c_str());
    const int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(err, 2), ::dup2(null, 1);
    std::vector<char*> argv{const_cast<char*>(AILS_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(AILS_BINARY, argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  std::ifstream in(errPath);
  std::ostringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// A run that asks the LLM for two O1 candidates.
std::vector<std::string> evolveArgs(const std::string& archive, std::vector<std::string> more) {
  std::vector<std::string> args{"evolve",
                                "--archive",
                                archive,
                                "--instance",
                                "X-n101-k25",
                                "--instances-dir",
                                AILS_INSTANCES_DIR,
                                "--population",
                                "2",
                                "--generations",
                                "1",
                                "--operators",
                                "O1",
                                "--offspring-per-operator",
                                "2",
                                "--iterations",
                                "10",
                                "--quiet",
                                "--no-validate",
                                "--llm-retries",
                                "0",
                                "--llm-outage-limit",
                                "0"};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

const std::map<std::string, std::optional<std::string>> kNoOpenAiEnv{{"OPENAI_BASE_URL", std::nullopt},
                                                                     {"OPENAI_API_KEY", std::nullopt}};

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(EvolveLlmCommand, TakesTheEndpointAndKeyFromTheOpenAiVariables) {
  LoopbackServer server;
  server.setResponder([](const std::string&) { return CannedResponse{401, R"({"error":"no"})", {}, 0}; });
  const Outcome run = runAils(evolveArgs(freshPath("env.sqlite"), {}),
                              {{"OPENAI_BASE_URL", server.baseUrl()}, {"OPENAI_API_KEY", "test-key-123"}});
  EXPECT_EQ(run.exitCode, 2) << run.err;
  EXPECT_NE(run.err.find("LLM endpoint from OPENAI_BASE_URL: " + server.baseUrl()), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("HTTP 401"), std::string::npos) << run.err;
  const auto received = server.received();
  ASSERT_FALSE(received.empty()) << run.err;
  EXPECT_EQ(received[0].target, "/v1/chat/completions");
  EXPECT_NE(received[0].head.find("authorization: bearer test-key-123"), std::string::npos) << received[0].head;
  const auto body = nlohmann::json::parse(received[0].body);
  EXPECT_EQ(body["max_completion_tokens"], 2048) << "generic server: " << body.dump();
  EXPECT_FALSE(body.contains("max_tokens"));
}

TEST(EvolveLlmCommand, TheFlagsOverrideTheOpenAiVariables) {
  LoopbackServer server;
  server.setResponder([](const std::string&) { return CannedResponse{401, R"({"error":"no"})", {}, 0}; });
  const Outcome run = runAils(
      evolveArgs(freshPath("flags.sqlite"), {"--llm-url", server.baseUrl(), "--llm-key-env", "AILS_TEST_OTHER_KEY"}),
      {{"OPENAI_BASE_URL", "http://127.0.0.1:1/v1"},
       {"OPENAI_API_KEY", "not-this-one"},
       {"AILS_TEST_OTHER_KEY", "this-one"}});
  EXPECT_EQ(run.exitCode, 2) << run.err;
  EXPECT_EQ(run.err.find("from OPENAI_BASE_URL"), std::string::npos) << run.err;
  const auto received = server.received();
  ASSERT_FALSE(received.empty()) << run.err;
  EXPECT_NE(received[0].head.find("authorization: bearer this-one"), std::string::npos) << received[0].head;
}

TEST(EvolveLlmCommand, WithoutUrlOrVariableTheRunIsOffline) {
  const Outcome run = runAils(evolveArgs(freshPath("offline.sqlite"), {}), kNoOpenAiEnv);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(run.err.find("LLM"), std::string::npos) << run.err;
}

TEST(EvolveLlmCommand, SendsVllmStructuredOutputs) {
  LoopbackServer server;
  server.setResponder([](const std::string&) { return CannedResponse{401, R"({"error":"no"})", {}, 0}; });
  const Outcome run = runAils(
      evolveArgs(freshPath("vllm.sqlite"), {"--llm-url", server.baseUrl(), "--llm-grammar", "vllm"}), kNoOpenAiEnv);
  EXPECT_EQ(run.exitCode, 2) << run.err;
  EXPECT_EQ(run.err.find("warning"), std::string::npos) << run.err;
  ASSERT_GE(server.requestCount(), 1) << run.err;
  const auto body = nlohmann::json::parse(server.requests()[0]);
  EXPECT_TRUE(body["structured_outputs"].contains("grammar")) << body.dump().substr(0, 300);
  EXPECT_FALSE(body.contains("guided_grammar"));
  EXPECT_EQ(body["max_completion_tokens"], 2048);
}

TEST(EvolveLlmCommand, WarnsOnceThatOllamaDropsTheGrammar) {
  LoopbackServer server;
  server.setResponder([](const std::string&) {
    return CannedResponse{200,
                          chatReply("{Takes a random customer and its neighbours.}\n```rh\nruin near() {\n"
                                    "    let centre = random_customer()\n    select(centre)\n"
                                    "    for c in neighbours(centre) {\n        if count() >= omega {\n"
                                    "            break\n        }\n        select(c)\n    }\n}\n```\n"),
                          {},
                          0};
  });
  const Outcome run = runAils(evolveArgs(freshPath("ollama.sqlite"), {"--llm-url", server.baseUrl(), "--llm-server",
                                                                      "ollama", "--llm-grammar", "llama"}),
                              kNoOpenAiEnv);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_GE(server.requestCount(), 2);
  EXPECT_EQ(occurrences(run.err, "warning: --llm-grammar llama: Ollama's OpenAI-compatible endpoint drops"), 1u)
      << run.err;
  const auto body = nlohmann::json::parse(server.requests()[0]);
  EXPECT_EQ(body["max_tokens"], 2048) << "Ollama ignores max_completion_tokens";
  EXPECT_FALSE(body.contains("max_completion_tokens"));
}

}  // namespace
}  // namespace ails::test

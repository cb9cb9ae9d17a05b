// What each kind of server gets: the kind guessed, the token-limit field, the
// warning for a grammar it ignores, the hint for a refused field.

#include "evolve/LlmServer.h"

#include <gtest/gtest.h>

namespace ails::evolve {
namespace {

TEST(LlmServer, AutoKnowsOpenAiByItsHostAndOllamaByItsPort) {
  EXPECT_EQ(guessLlmServer("https://api.openai.com/v1", "none"), LlmServer::OpenAi);
  EXPECT_EQ(guessLlmServer("http://127.0.0.1:11434/v1", "llama"), LlmServer::Ollama);
  EXPECT_EQ(guessLlmServer("http://user:pw@gpu-box:11434/v1", "none"), LlmServer::Ollama);
  EXPECT_EQ(guessLlmServer("http://127.0.0.1:8080/v1", "llama"), LlmServer::LlamaCpp);
  EXPECT_EQ(guessLlmServer("http://127.0.0.1:8000/v1", "vllm"), LlmServer::Vllm);
  EXPECT_EQ(guessLlmServer("http://127.0.0.1:8000/v1", "vllm-guided"), LlmServer::Vllm);
  EXPECT_EQ(guessLlmServer("http://[::1]:8000/v1", "none"), LlmServer::Generic);
}

TEST(LlmServer, NamesRoundTrip) {
  for (const auto kind :
       {LlmServer::Generic, LlmServer::OpenAi, LlmServer::Vllm, LlmServer::LlamaCpp, LlmServer::Ollama})
    EXPECT_EQ(llmServerNamed(llmServerName(kind)), kind);
  EXPECT_FALSE(llmServerNamed("llama"));
}

TEST(LlmServer, MaxTokensWhereMaxCompletionTokensIsIgnored) {
  EXPECT_EQ(defaultMaxTokensField(LlmServer::OpenAi), "max_completion_tokens");
  EXPECT_EQ(defaultMaxTokensField(LlmServer::Vllm), "max_completion_tokens");
  EXPECT_EQ(defaultMaxTokensField(LlmServer::Generic), "max_completion_tokens");
  EXPECT_EQ(defaultMaxTokensField(LlmServer::Ollama), "max_tokens");
  EXPECT_EQ(defaultMaxTokensField(LlmServer::LlamaCpp), "max_tokens");
}

TEST(LlmServer, WarnsOfAGrammarTheServerIgnores) {
  EXPECT_NE(ignoredGrammarWarning(LlmServer::Ollama, "llama").find("Ollama"), std::string::npos);
  EXPECT_NE(ignoredGrammarWarning(LlmServer::OpenAi, "vllm").find("OpenAI"), std::string::npos);
  EXPECT_NE(ignoredGrammarWarning(LlmServer::LlamaCpp, "vllm").find("llama.cpp"), std::string::npos);
  EXPECT_NE(ignoredGrammarWarning(LlmServer::Vllm, "llama").find("structured_outputs"), std::string::npos);
  EXPECT_EQ(ignoredGrammarWarning(LlmServer::Ollama, "none"), "");
  EXPECT_EQ(ignoredGrammarWarning(LlmServer::LlamaCpp, "llama"), "");
  EXPECT_EQ(ignoredGrammarWarning(LlmServer::Vllm, "vllm"), "");
  EXPECT_EQ(ignoredGrammarWarning(LlmServer::Generic, "vllm"), "");
}

TEST(LlmServer, HintsAtTheFieldA400Names) {
  EXPECT_NE(badRequestHint(R"({"param":"max_completion_tokens"})", "max_completion_tokens")
                .find("--llm-max-tokens-field max_tokens"),
            std::string::npos);
  EXPECT_NE(badRequestHint("Unrecognized request argument supplied: 'grammar'", "max_tokens").find("--llm-grammar"),
            std::string::npos);
  EXPECT_EQ(badRequestHint(R"({"error":"messages must not be empty"})", "max_tokens"), "");
}

}  // namespace
}  // namespace ails::evolve

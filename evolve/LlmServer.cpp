#include "evolve/LlmServer.h"

#include <array>
#include <utility>

namespace ails::evolve {
namespace {

constexpr std::array<std::pair<LlmServer, const char*>, 5> kNames{{{LlmServer::Generic, "generic"},
                                                                   {LlmServer::OpenAi, "openai"},
                                                                   {LlmServer::Vllm, "vllm"},
                                                                   {LlmServer::LlamaCpp, "llama.cpp"},
                                                                   {LlmServer::Ollama, "ollama"}}};

// scheme://host[:port]/path -> host and port ("" when none is written).
std::pair<std::string, std::string> hostAndPort(const std::string& url) {
  std::size_t start = url.find("://");
  start = start == std::string::npos ? 0 : start + 3;
  const std::size_t end = url.find_first_of("/?#", start);
  std::string authority = url.substr(start, end == std::string::npos ? std::string::npos : end - start);
  if (const std::size_t at = authority.rfind('@'); at != std::string::npos) authority.erase(0, at + 1);
  const std::size_t colon = authority.rfind(':');
  if (colon == std::string::npos || authority.find(']', colon) != std::string::npos) return {authority, ""};
  return {authority.substr(0, colon), authority.substr(colon + 1)};
}

}  // namespace

const char* llmServerName(LlmServer server) {
  for (const auto& [kind, name] : kNames)
    if (kind == server) return name;
  return "generic";
}

std::optional<LlmServer> llmServerNamed(std::string_view name) {
  for (const auto& [kind, known] : kNames)
    if (name == known) return kind;
  return std::nullopt;
}

LlmServer guessLlmServer(const std::string& baseUrl, const std::string& grammar) {
  const auto [host, port] = hostAndPort(baseUrl);
  if (host == "api.openai.com") return LlmServer::OpenAi;
  if (port == "11434") return LlmServer::Ollama;
  if (grammar == "llama") return LlmServer::LlamaCpp;
  if (grammar == "vllm" || grammar == "vllm-guided") return LlmServer::Vllm;
  return LlmServer::Generic;
}

std::string defaultMaxTokensField(LlmServer server) {
  return server == LlmServer::Ollama || server == LlmServer::LlamaCpp ? "max_tokens" : "max_completion_tokens";
}

std::string ignoredGrammarWarning(LlmServer server, const std::string& grammar) {
  if (grammar == "none") return "";
  const std::string given = "--llm-grammar " + grammar;
  switch (server) {
    case LlmServer::OpenAi:
      return given +
             ": OpenAI's API takes no GBNF grammar (it ignores or refuses the field); the answers are not "
             "constrained. Use --llm-grammar none with OpenAI";
    case LlmServer::Ollama:
      return given +
             ": Ollama's OpenAI-compatible endpoint drops the grammar field; the answers are not "
             "constrained. Use --llm-grammar none with Ollama, or serve the model with llama.cpp";
    case LlmServer::LlamaCpp:
      if (grammar != "llama")
        return given +
               ": llama.cpp's server reads \"grammar\" (--llm-grammar llama), not the vLLM field sent; the "
               "answers are not constrained";
      return "";
    case LlmServer::Vllm:
      if (grammar == "llama")
        return given +
               ": vLLM ignores \"grammar\"; it reads structured_outputs (--llm-grammar vllm, vLLM 0.12 and "
               "later) or guided_grammar (--llm-grammar vllm-guided, before 0.12)";
      return "";
    case LlmServer::Generic: return "";
  }
  return "";
}

std::string badRequestHint(const std::string& body, const std::string& maxTokensField) {
  const auto names = [&body](const std::string& field) {
    return body.find("'" + field + "'") != std::string::npos || body.find("\"" + field + "\"") != std::string::npos ||
           body.find("`" + field + "`") != std::string::npos;
  };
  const std::string other = maxTokensField == "max_tokens" ? "max_completion_tokens" : "max_tokens";
  if (names(maxTokensField))
    return "the server refuses the field " + maxTokensField + ": try --llm-max-tokens-field " + other;
  for (const char* grammarField : {"grammar", "structured_outputs", "guided_grammar"})
    if (names(grammarField))
      return std::string("the server refuses the field ") + grammarField +
             ": give --llm-grammar the server's kind (llama, vllm, vllm-guided) or none";
  return "";
}

}  // namespace ails::evolve

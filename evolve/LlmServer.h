#pragma once
// The kinds of OpenAI-compatible server `ails evolve` talks to, and what each
// takes: where the grammar goes (if anywhere), which field limits the answer's
// length, and which grammar settings it ignores (docs/EVOLVE.md has the table).

#include <optional>
#include <string>
#include <string_view>

namespace ails::evolve {

enum class LlmServer { Generic, OpenAi, Vllm, LlamaCpp, Ollama };

const char* llmServerName(LlmServer server);  // generic, openai, vllm, llama.cpp, ollama
std::optional<LlmServer> llmServerNamed(std::string_view name);

// The server `--llm-server auto` assumes: api.openai.com by its host, Ollama by
// its port (11434), else the one the grammar setting is for, else generic.
LlmServer guessLlmServer(const std::string& baseUrl, const std::string& grammar);

// max_completion_tokens, except where a server ignores it (Ollama) or only its
// newer builds read it (llama.cpp before February 2026): max_tokens there.
std::string defaultMaxTokensField(LlmServer server);

// Why `server` will not constrain decoding with the grammar setting; empty when
// it will, or when no grammar is sent, or the server is not known.
std::string ignoredGrammarWarning(LlmServer server, const std::string& grammar);

// A hint for an HTTP 400 whose body names a field of the request; empty when it names none.
std::string badRequestHint(const std::string& responseBody, const std::string& maxTokensField);

}  // namespace ails::evolve

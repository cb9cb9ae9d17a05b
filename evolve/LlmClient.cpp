#include "evolve/LlmClient.h"

#include "evolve/LlmServer.h"

#include <curl/curl.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <mutex>
#include <random>
#include <thread>

namespace ails::evolve {
namespace {

struct HttpResult {
  long status = 0;
  std::string body;
  std::string curlError;          // transport failure (refused, timeout, ...)
  double retryAfterSeconds = -1;  // from a Retry-After header
};

std::size_t appendBody(char* data, std::size_t size, std::size_t count, void* out) {
  static_cast<std::string*>(out)->append(data, size * count);
  return size * count;
}

// Retry-After is either delta-seconds or an HTTP date.
std::size_t readHeader(char* data, std::size_t size, std::size_t count, void* out) {
  std::string line(data, size * count);
  auto* result = static_cast<HttpResult*>(out);
  const std::string name = "retry-after:";
  std::string lower = line.substr(0, name.size());
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower == name) {
    std::string value = line.substr(name.size());
    value.erase(0, value.find_first_not_of(" \t"));
    value.erase(value.find_last_not_of(" \t\r\n") + 1);
    char* end = nullptr;
    const double seconds = std::strtod(value.c_str(), &end);
    if (end != value.c_str() && *end == '\0')
      result->retryAfterSeconds = std::max(0.0, seconds);
    else if (const time_t when = curl_getdate(value.c_str(), nullptr); when > 0)
      result->retryAfterSeconds = std::max(0.0, std::difftime(when, std::time(nullptr)));
  }
  return size * count;
}

HttpResult post(const std::string& url, const std::string& body, const std::string& apiKey, double timeoutSeconds) {
  HttpResult result;
  CURL* curl = curl_easy_init();
  if (!curl) {
    result.curlError = "curl_easy_init failed";
    return result;
  }
  curl_slist* headers = curl_slist_append(nullptr, "Content-Type: application/json");
  if (!apiKey.empty()) headers = curl_slist_append(headers, ("Authorization: Bearer " + apiKey).c_str());
  char error[CURL_ERROR_SIZE] = "";
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
  curl_easy_setopt(curl, CURLOPT_POSTFIELDS, body.c_str());
  curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, appendBody);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &result.body);
  curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, readHeader);
  curl_easy_setopt(curl, CURLOPT_HEADERDATA, &result);
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, static_cast<long>(timeoutSeconds * 1000));
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, static_cast<long>(std::min(timeoutSeconds, 30.0) * 1000));
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);  // safe with threads
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, error);
  const CURLcode rc = curl_easy_perform(curl);
  if (rc != CURLE_OK)
    result.curlError = error[0] ? error : curl_easy_strerror(rc);
  else
    curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &result.status);
  curl_slist_free_all(headers);
  curl_easy_cleanup(curl);
  return result;
}

std::string excerpt(const std::string& body) { return body.size() > 300 ? body.substr(0, 300) + "..." : body; }

// What a down or overloaded endpoint answers: retrying later can change it.
bool isOutageStatus(long status) { return status == 408 || status == 429 || status >= 500; }

}  // namespace

LlmClient::LlmClient(LlmSettings settings, OutagePolicy outage)
    : settings_(std::move(settings)), outage_(std::move(outage)), slots_(std::max(1, settings_.concurrency)) {
  static std::once_flag init;
  std::call_once(init, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
  if (const char* key = std::getenv(settings_.apiKeyEnv.c_str())) apiKey_ = key;
  while (!settings_.baseUrl.empty() && settings_.baseUrl.back() == '/') settings_.baseUrl.pop_back();
}

nlohmann::json LlmClient::requestBody(const std::vector<ChatMessage>& messages, const std::string& grammar) const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& m : messages) list.push_back({{"role", m.role}, {"content", m.content}});
  nlohmann::json body = {{"model", settings_.model},
                         {"messages", list},
                         {"temperature", settings_.temperature},
                         {settings_.maxTokensField, settings_.maxTokens}};
  if (grammar.empty()) return body;
  if (settings_.grammar == "llama") body["grammar"] = grammar;
  if (settings_.grammar == "vllm") body["structured_outputs"] = {{"grammar", grammar}};
  if (settings_.grammar == "vllm-guided") body["guided_grammar"] = grammar;
  return body;
}

ChatReply LlmClient::complete(const nlohmann::json& body) {
  const std::string url = settings_.baseUrl + "/chat/completions";
  const std::string text = body.dump();
  thread_local std::mt19937_64 jitter(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  const WaitClock& clock = outage_.policy().clock;
  std::string lastProblem;
  for (int attempt = 0;; ++attempt) {
    HttpResult http;
    {
      slots_.acquire();
      http = post(url, text, apiKey_, settings_.timeoutSeconds);
      slots_.release();
    }
    bool outage = true;  // what the last failure says of the endpoint
    if (http.curlError.empty() && http.status == 200) {
      try {
        const auto reply = nlohmann::json::parse(http.body);
        ChatReply out;
        const auto& choice = reply.at("choices").at(0);
        out.content = choice.at("message").at("content").get<std::string>();
        if (choice.contains("finish_reason") && choice["finish_reason"].is_string())
          out.finishReason = choice["finish_reason"].get<std::string>();
        if (reply.contains("usage") && reply["usage"].is_object()) {
          out.promptTokens = reply["usage"].value("prompt_tokens", 0LL);
          out.completionTokens = reply["usage"].value("completion_tokens", 0LL);
        }
        out.attempts = attempt + 1;
        tokens_ += out.promptTokens + out.completionTokens;
        outage_.answered();
        return out;
      } catch (const nlohmann::json::exception& e) {
        lastProblem = std::string("malformed response (") + e.what() + "): " + excerpt(http.body);
        outage = false;
      }
    } else if (!http.curlError.empty()) {
      lastProblem = url + ": " + http.curlError;
    } else {
      lastProblem = url + ": HTTP " + std::to_string(http.status) + ": " + excerpt(http.body);
      // Retrying cannot change the answer to a request the server refuses.
      if (!isOutageStatus(http.status)) {
        const std::string hint = http.status == 400 ? badRequestHint(http.body, settings_.maxTokensField) : "";
        throw LlmError(hint.empty() ? lastProblem : lastProblem + "\n" + hint);
      }
    }
    if (attempt < settings_.retries) {
      double wait = http.retryAfterSeconds >= 0 ? http.retryAfterSeconds
                                                : settings_.backoffSeconds * std::pow(2.0, attempt) *
                                                      std::uniform_real_distribution<double>(0.5, 1.0)(jitter);
      clock.sleep(std::min(wait, 300.0));
      continue;
    }
    if (!outage || !outage_.waitToRetry(lastProblem)) {
      std::string why = " (after " + std::to_string(attempt + 1) + " attempts";
      if (outage && outage_.abandoned())
        why += "; stopped waiting for the endpoint";
      else if (outage && outage_.policy().limitSeconds > 0)
        why += "; the endpoint was down for " + formatDuration(outage_.downFor()) + ", the outage limit";
      throw LlmError(lastProblem + why + ")");
    }
  }
}

}  // namespace ails::evolve

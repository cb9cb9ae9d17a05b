#include "tests/evolve/FileAnswerer.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace ails::test {
namespace fs = std::filesystem;

namespace {

void writeFile(const fs::path& path, const std::string& text) {
  const fs::path partial = path.string() + ".partial";
  std::ofstream(partial, std::ios::binary) << text;
  fs::rename(partial, path);  // whoever watches the folder never sees half a file
}

int estimatedTokens(const std::string& text) { return static_cast<int>((text.size() + 3) / 4); }

}  // namespace

std::string renderMessages(const std::string& body) {
  const nlohmann::json request = nlohmann::json::parse(body, nullptr, false);
  if (request.is_discarded() || !request.contains("messages")) return body;
  std::ostringstream out;
  for (const auto& m : request["messages"])
    out << "## " << m.value("role", "?") << "\n\n" << m.value("content", "") << "\n\n";
  return out.str();
}

FileAnswerer::FileAnswerer(std::string dir, double timeoutSeconds, int firstRequest)
    : dir_(std::move(dir)), timeoutSeconds_(timeoutSeconds), next_(firstRequest) {
  fs::create_directories(dir_);
}

CannedResponse FileAnswerer::answer(const std::string& body) {
  const int k = next_.fetch_add(1);
  const fs::path stem = fs::path(dir_) / ("request-" + std::to_string(k));
  writeFile(stem.string() + ".json", body);
  writeFile(stem.string() + ".md", renderMessages(body));
  const fs::path answerPath = fs::path(dir_) / ("answer-" + std::to_string(k) + ".md");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds_);
  while (!fs::exists(answerPath)) {
    if (std::chrono::steady_clock::now() > deadline)
      return {504, R"({"error":{"message":"no answer file for request )" + std::to_string(k) + R"( in time"}})", {}, 0};
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  std::ifstream in(answerPath, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::string prompt;
  const nlohmann::json request = nlohmann::json::parse(body, nullptr, false);
  if (!request.is_discarded() && request.contains("messages"))
    for (const auto& m : request["messages"]) prompt += m.value("content", "");
  return {200, chatReply(text.str(), estimatedTokens(prompt), estimatedTokens(text.str())), {}, 0};
}

}  // namespace ails::test

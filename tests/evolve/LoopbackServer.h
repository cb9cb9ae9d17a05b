#pragma once
// A real HTTP/1.1 server on 127.0.0.1 (an ephemeral port unless given) for
// the LLM client tests and the file-backed server: it answers each request with the next scripted response (status,
// headers, body, delay) and records what it received (path, headers, body). A thread per
// connection, "Connection: close"; it stops when destroyed.

#include <atomic>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace ails::test {

struct CannedResponse {
  int status = 200;
  std::string body;
  std::vector<std::string> headers;  // "Name: value"
  int delayMs = 0;
};

// A chat-completions reply with the given assistant text, token counts and finish_reason.
std::string chatReply(const std::string& content, int promptTokens = 10, int completionTokens = 20,
                      const std::string& finishReason = "stop");

struct ReceivedRequest {
  std::string target;  // the request line's path, e.g. /v1/chat/completions
  std::string head;    // the request line and headers, lower-cased
  std::string body;
};

class LoopbackServer {
 public:
  explicit LoopbackServer(int port = 0);  // 0: an ephemeral port
  ~LoopbackServer();

  void enqueue(CannedResponse response);
  // Answers a request (its body) when the script is empty; without one, a 500.
  void setResponder(std::function<CannedResponse(const std::string&)> responder);
  std::string baseUrl() const;                // http://127.0.0.1:PORT/v1
  std::vector<std::string> requests() const;  // bodies received, in order
  std::vector<ReceivedRequest> received() const;
  int requestCount() const;

 private:
  void serve();
  void handle(int client);

  int listener_ = -1;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  mutable std::mutex mutex_;
  std::deque<CannedResponse> script_;
  std::vector<ReceivedRequest> received_;
  std::function<CannedResponse(const std::string&)> responder_;
  std::vector<std::thread> handlers_;  // owned by the serving thread
  std::thread thread_;
};

}  // namespace ails::test

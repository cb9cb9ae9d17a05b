#include "tests/evolve/LoopbackServer.h"

#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace ails::test {

std::string chatReply(const std::string& content, int promptTokens, int completionTokens,
                      const std::string& finishReason) {
  return nlohmann::json{
      {"id", "test"},
      {"object", "chat.completion"},
      {"choices",
       {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", content}}}, {"finish_reason", finishReason}}}},
      {"usage",
       {{"prompt_tokens", promptTokens},
        {"completion_tokens", completionTokens},
        {"total_tokens", promptTokens + completionTokens}}}}
      .dump();
}

LoopbackServer::LoopbackServer(int port) {
  listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listener_ < 0) throw std::runtime_error("socket");
  const int yes = 1;
  ::setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(listener_, 16) != 0)
    throw std::runtime_error("bind/listen on 127.0.0.1:" + std::to_string(port));
  socklen_t length = sizeof address;
  ::getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
  thread_ = std::thread([this] { serve(); });
}

LoopbackServer::~LoopbackServer() {
  stopping_ = true;
  thread_.join();
  ::close(listener_);
}

void LoopbackServer::enqueue(CannedResponse response) {
  std::lock_guard lock(mutex_);
  script_.push_back(std::move(response));
}

void LoopbackServer::setResponder(std::function<CannedResponse(const std::string&)> responder) {
  std::lock_guard lock(mutex_);
  responder_ = std::move(responder);
}

std::string LoopbackServer::baseUrl() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }

std::vector<std::string> LoopbackServer::requests() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> bodies;
  for (const auto& r : received_) bodies.push_back(r.body);
  return bodies;
}

std::vector<ReceivedRequest> LoopbackServer::received() const {
  std::lock_guard lock(mutex_);
  return received_;
}

int LoopbackServer::requestCount() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(received_.size());
}

void LoopbackServer::serve() {
  while (!stopping_) {
    pollfd p{listener_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    const int client = ::accept(listener_, nullptr, nullptr);
    if (client < 0) continue;
    // One thread per connection, so that a slow reply does not hold up the next request.
    handlers_.emplace_back([this, client] {
      handle(client);
      ::close(client);
    });
  }
  for (auto& h : handlers_) h.join();
}

void LoopbackServer::handle(int client) {
  // Read the head, then Content-Length bytes of body (bounded: 16 MB, 10 s).
  std::string data;
  char buffer[65536];
  std::size_t headEnd = std::string::npos, wanted = 0;
  std::string head;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline && data.size() < (16u << 20)) {
    pollfd p{client, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const ssize_t n = ::recv(client, buffer, sizeof buffer, 0);
    if (n <= 0) return;
    data.append(buffer, static_cast<std::size_t>(n));
    if (headEnd == std::string::npos && (headEnd = data.find("\r\n\r\n")) != std::string::npos) {
      head = data.substr(0, headEnd);
      for (char& c : head) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      const std::size_t at = head.find("content-length:");
      wanted = at == std::string::npos ? 0 : std::stoul(head.substr(at + 15));
    }
    if (headEnd != std::string::npos && data.size() >= headEnd + 4 + wanted) break;
  }
  if (headEnd == std::string::npos) return;
  CannedResponse response{500, R"({"error":"no scripted response left"})", {}, 0};
  const std::string body = data.substr(headEnd + 4, wanted);
  std::function<CannedResponse(const std::string&)> responder;
  {
    std::lock_guard lock(mutex_);
    const std::size_t pathStart = head.find(' ') + 1;
    received_.push_back({head.substr(pathStart, head.find(' ', pathStart) - pathStart), head, body});
    if (!script_.empty()) {
      response = script_.front();
      script_.pop_front();
    } else {
      responder = responder_;
    }
  }
  // Outside the lock: a responder may take minutes (a file answered by hand).
  if (responder) response = responder(body);
  if (response.delayMs > 0) std::this_thread::sleep_for(std::chrono::milliseconds(response.delayMs));
  std::string reply = "HTTP/1.1 " + std::to_string(response.status) + " Scripted\r\nContent-Type: application/json\r\n";
  for (const auto& h : response.headers) reply += h + "\r\n";
  reply += "Content-Length: " + std::to_string(response.body.size()) + "\r\nConnection: close\r\n\r\n" + response.body;
  for (std::size_t sent = 0; sent < reply.size();) {
    const ssize_t n = ::send(client, reply.data() + sent, reply.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;
    sent += static_cast<std::size_t>(n);
  }
}

}  // namespace ails::test

// Waiting out an LLM endpoint that is down, against a real server on
// loopback, with a clock that only moves when the client sleeps.

#include "evolve/LlmClient.h"
#include "tests/evolve/LoopbackServer.h"

#include <gtest/gtest.h>

#include <numeric>

namespace ails::test {
namespace {

using namespace evolve;

// Time moves only when the client sleeps; the pauses (whole waits, not their slices) and the lines reported are kept.
struct FakeTime {
  double now = 1000;
  std::vector<std::string> lines;

  OutagePolicy policy(double limitSeconds) {
    OutagePolicy p;
    p.limitSeconds = limitSeconds;
    p.clock = {[this] { return now; }, [this](double seconds) { now += seconds; }};
    p.report = [this](const std::string& line) { lines.push_back(line); };
    return p;
  }
};

LlmSettings settingsFor(const std::string& url, int retries) {
  LlmSettings s;
  s.baseUrl = url;
  s.apiKeyEnv = "AILS_TEST_NO_SUCH_KEY";
  s.timeoutSeconds = 5;
  s.retries = retries;
  s.backoffSeconds = 1;
  return s;
}

// The URL of a port nothing listens on any more.
std::string closedUrl() {
  LoopbackServer server;
  return server.baseUrl();
}

// "next try in 1 min" in each pause line, in order.
std::vector<std::string> announcedPauses(const std::vector<std::string>& lines) {
  std::vector<std::string> pauses;
  for (const auto& line : lines)
    if (const auto at = line.find("next try in "); at != std::string::npos)
      pauses.push_back(line.substr(at + 12, line.find(" (", at) - at - 12));
  return pauses;
}

TEST(LlmOutage, WaitsOutAServerThatFailsThenAnswers) {
  LoopbackServer server;
  for (int i = 0; i < 5; ++i) server.enqueue({503, "overloaded", {}, 0});
  server.enqueue({200, chatReply("back"), {}, 0});
  FakeTime time;
  LlmClient client(settingsFor(server.baseUrl(), 1), time.policy(3600));
  const ChatReply reply = client.complete(client.requestBody({{"user", "x"}}, ""));
  EXPECT_EQ(reply.content, "back");
  EXPECT_EQ(reply.attempts, 6);
  EXPECT_EQ(server.requestCount(), 6);
  // One backoff retry, then pauses doubling from 30 s: 30 + 60 + 120 + 240.
  EXPECT_EQ(announcedPauses(time.lines), (std::vector<std::string>{"30 s", "1 min", "2 min", "4 min"}));
  ASSERT_EQ(time.lines.size(), 5u);
  EXPECT_NE(time.lines[0].find("HTTP 503: overloaded"), std::string::npos) << time.lines[0];
  EXPECT_NE(time.lines[0].find("stops after 1 h down"), std::string::npos) << time.lines[0];
  EXPECT_NE(time.lines[1].find("unavailable for 30 s"), std::string::npos) << time.lines[1];
  EXPECT_EQ(time.lines[4], "LLM endpoint answers again after 7 min 30 s down");
}

TEST(LlmOutage, StopsAtTheLimitWhenTheEndpointNeverComesBack) {
  const std::string url = closedUrl();
  FakeTime time;
  LlmClient client(settingsFor(url, 0), time.policy(1000));
  const double start = time.now;
  try {
    client.complete(client.requestBody({{"user", "x"}}, ""));
    FAIL() << "expected LlmError";
  } catch (const LlmError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(url), std::string::npos) << what;
    EXPECT_NE(what.find("the endpoint was down for 16 min 40 s, the outage limit"), std::string::npos) << what;
    EXPECT_NE(what.find("after 7 attempts"), std::string::npos) << what;
  }
  // Doubling, capped at 5 min, the last pause cut to end at the limit: a try at the limit itself.
  EXPECT_EQ(announcedPauses(time.lines),
            (std::vector<std::string>{"30 s", "1 min", "2 min", "4 min", "5 min", "4 min 10 s"}));
  EXPECT_DOUBLE_EQ(time.now - start, 1000);
}

TEST(LlmOutage, ARequestTheServerRefusesStopsAtOnce) {
  for (const int status : {400, 401, 422}) {
    LoopbackServer server;
    server.enqueue({status, R"({"error":"invalid api key"})", {}, 0});
    FakeTime time;
    LlmClient client(settingsFor(server.baseUrl(), 3), time.policy(1800));
    try {
      client.complete(client.requestBody({{"user", "x"}}, ""));
      FAIL() << "expected LlmError for " << status;
    } catch (const LlmError& e) {
      EXPECT_NE(std::string(e.what()).find("HTTP " + std::to_string(status) + ": {\"error\":\"invalid api key\"}"),
                std::string::npos)
          << e.what();
    }
    EXPECT_EQ(server.requestCount(), 1);
    EXPECT_TRUE(time.lines.empty());
    EXPECT_EQ(time.now, 1000);
  }
}

TEST(LlmOutage, RateLimitsAndTimeoutsCountAsAnOutage) {
  LoopbackServer server;
  server.enqueue({429, R"({"error":"rate limited"})", {}, 0});
  server.enqueue({200, chatReply("too late"), {}, 1500});
  server.enqueue({200, chatReply("in time"), {}, 0});
  FakeTime time;
  LlmSettings s = settingsFor(server.baseUrl(), 0);
  s.timeoutSeconds = 0.5;
  LlmClient client(s, time.policy(1800));
  EXPECT_EQ(client.complete(client.requestBody({{"user", "x"}}, "")).content, "in time");
  EXPECT_EQ(announcedPauses(time.lines), (std::vector<std::string>{"30 s", "1 min"}));
  EXPECT_NE(time.lines[0].find("HTTP 429"), std::string::npos) << time.lines[0];
  EXPECT_NE(time.lines[1].find("timed out"), std::string::npos) << time.lines[1];
}

TEST(LlmOutage, AMalformedAnswerIsNoOutage) {
  LoopbackServer server;
  server.enqueue({200, "{not json", {}, 0});
  FakeTime time;
  LlmClient client(settingsFor(server.baseUrl(), 0), time.policy(1800));
  EXPECT_THROW(client.complete(client.requestBody({{"user", "x"}}, "")), LlmError);
  EXPECT_TRUE(time.lines.empty());
}

TEST(LlmOutage, WithoutALimitTheRetriesAreAll) {
  FakeTime time;
  LlmClient client(settingsFor(closedUrl(), 2), time.policy(0));
  EXPECT_THROW(client.complete(client.requestBody({{"user", "x"}}, "")), LlmError);
  EXPECT_TRUE(time.lines.empty());
  EXPECT_LT(time.now - 1000, 3.0);  // the two backoffs of 1 s and 2 s, times a factor in [0.5, 1)
}

TEST(LlmOutage, StopWaitingEndsTheWait) {
  FakeTime time;
  OutagePolicy policy = time.policy(1800);
  LlmClient* self = nullptr;
  // Interrupted during the first pause, as by Ctrl-C.
  policy.clock.sleep = [&](double seconds) {
    time.now += seconds;
    self->stopWaiting();
  };
  LlmClient client(settingsFor(closedUrl(), 0), policy);
  self = &client;
  try {
    client.complete(client.requestBody({{"user", "x"}}, ""));
    FAIL() << "expected LlmError";
  } catch (const LlmError& e) {
    EXPECT_NE(std::string(e.what()).find("stopped waiting for the endpoint"), std::string::npos) << e.what();
  }
  EXPECT_EQ(time.lines.size(), 1u);
  EXPECT_LE(time.now - 1000, 1.0);
}

TEST(LlmOutage, FormatsDurations) {
  EXPECT_EQ(formatDuration(0), "0 s");
  EXPECT_EQ(formatDuration(45), "45 s");
  EXPECT_EQ(formatDuration(270), "4 min 30 s");
  EXPECT_EQ(formatDuration(3900), "1 h 5 min");
}

}  // namespace
}  // namespace ails::test

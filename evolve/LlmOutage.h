#pragma once
// How the LLM client rides out an endpoint that is down: once a request has
// used up its retries on an outage (no connection, a timeout, HTTP 5xx or
// 429), requests wait with pauses that double from firstPauseSeconds up to
// maxPauseSeconds and try again, one line reported per pause, until the
// endpoint has been failing for limitSeconds. The clock and the sleep are
// injectable so that tests do not wait.

#include <atomic>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

namespace ails::evolve {

struct WaitClock {
  std::function<double()> now;        // seconds on a steady clock
  std::function<void(double)> sleep;  // waits this many seconds
  static WaitClock real();
};

struct OutagePolicy {
  double limitSeconds = 0;  // 0: a request fails once its retries are used up
  double firstPauseSeconds = 30;
  double maxPauseSeconds = 300;
  WaitClock clock = WaitClock::real();
  std::function<void(const std::string&)> report;  // one line per pause; unset: stderr
};

// "45 s", "4 min 30 s", "1 h 5 min".
std::string formatDuration(double seconds);

// Shared by the requests of one client, so that requests failing together
// wait for the same next try and the pause is reported once.
class OutageWatch {
 public:
  explicit OutageWatch(OutagePolicy policy);

  // After `problem` ended a request's last retry: waits for the next try and
  // returns true, or returns false once the endpoint has been failing for the
  // limit (at once when the limit is 0) or abandon() was called.
  bool waitToRetry(const std::string& problem);
  // A request was answered: an outage under way is over.
  void answered();
  // Ends every wait (safe in a signal handler): waitToRetry returns false.
  void abandon() { abandoned_ = true; }
  bool abandoned() const { return abandoned_; }
  // How long the endpoint has been failing (0 when it is not).
  double downFor() const;
  const OutagePolicy& policy() const { return policy_; }

 private:
  void report(const std::string& line) const;

  OutagePolicy policy_;
  mutable std::mutex mutex_;
  std::optional<double> downSince_;
  double nextTry_ = 0;  // when the requests waiting try again
  double pause_ = 0;    // the pause after the next failure past nextTry_
  std::atomic<bool> abandoned_{false};
};

}  // namespace ails::evolve

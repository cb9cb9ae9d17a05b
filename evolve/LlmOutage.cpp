#include "evolve/LlmOutage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

namespace ails::evolve {

WaitClock WaitClock::real() {
  return {[] { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); },
          [](double seconds) { std::this_thread::sleep_for(std::chrono::duration<double>(seconds)); }};
}

std::string formatDuration(double seconds) {
  const long long total = std::llround(std::max(0.0, seconds));
  const long long h = total / 3600, min = total % 3600 / 60, s = total % 60;
  std::string text;
  if (h > 0) text += std::to_string(h) + " h";
  if (min > 0) text += (text.empty() ? "" : " ") + std::to_string(min) + " min";
  if (s > 0 || text.empty()) text += (text.empty() ? "" : " ") + std::to_string(s) + " s";
  return text;
}

OutageWatch::OutageWatch(OutagePolicy policy) : policy_(std::move(policy)) {}

void OutageWatch::report(const std::string& line) const {
  if (policy_.report)
    policy_.report(line);
  else
    std::fprintf(stderr, "%s\n", line.c_str());
}

bool OutageWatch::waitToRetry(const std::string& problem) {
  if (policy_.limitSeconds <= 0 || abandoned_) return false;
  double wakeAt = 0;
  {
    std::lock_guard lock(mutex_);
    const double now = policy_.clock.now();
    if (!downSince_) downSince_ = now, nextTry_ = now, pause_ = policy_.firstPauseSeconds;
    const double deadline = *downSince_ + policy_.limitSeconds;
    if (now >= deadline) return false;
    // The first request to fail since the last try sets the next one; the others wait for it.
    if (nextTry_ <= now) {
      const double pause = std::min(pause_, deadline - now);
      nextTry_ = now + pause;
      pause_ = std::min(2 * pause_, policy_.maxPauseSeconds);
      const std::string since = now > *downSince_ ? " for " + formatDuration(now - *downSince_) : "";
      report("LLM endpoint unavailable" + since + ": " + problem + "; next try in " + formatDuration(pause) +
             " (stops after " + formatDuration(policy_.limitSeconds) + " down)");
    }
    wakeAt = nextTry_;
  }
  // In slices, so that abandon() ends the wait soon.
  for (double left; !abandoned_ && (left = wakeAt - policy_.clock.now()) > 0;) policy_.clock.sleep(std::min(left, 1.0));
  return !abandoned_;
}

void OutageWatch::answered() {
  std::lock_guard lock(mutex_);
  if (!downSince_) return;
  report("LLM endpoint answers again after " + formatDuration(policy_.clock.now() - *downSince_) + " down");
  downSince_.reset();
}

double OutageWatch::downFor() const {
  std::lock_guard lock(mutex_);
  return downSince_ ? policy_.clock.now() - *downSince_ : 0;
}

}  // namespace ails::evolve

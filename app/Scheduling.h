#pragma once
// The CPU-side setup of a side-by-side comparison: which cores the arms may be
// pinned to, and a higher scheduling priority while it runs.

#include <optional>
#include <string>
#include <vector>

namespace ails::app {

// The CPUs this process may run on (sched_getaffinity), in increasing order.
std::vector<int> usableCpus();

// While it lives, the autogroup of this process (its session: the benchmark, its
// children and the shell that started it) competes with other sessions at nice
// -20 (/proc/self/autogroup); the previous value comes back when it ends, also
// on SIGINT, SIGTERM or SIGHUP. Needs root; otherwise error() says why and
// nothing changes.
class AutogroupPriority {
 public:
  AutogroupPriority();
  ~AutogroupPriority();
  AutogroupPriority(const AutogroupPriority&) = delete;
  AutogroupPriority& operator=(const AutogroupPriority&) = delete;
  const std::string& error() const { return error_; }

 private:
  std::string error_;
  bool raised_ = false;
};

// The autogroup's nice value, from "/autogroup-14 nice 0"; nullopt without autogroups.
std::optional<int> autogroupNice();

}  // namespace ails::app

#pragma once
// The CPU-side setup of a side-by-side comparison: which cores the arms may be
// pinned to, and a higher scheduling priority for the whole benchmark.

#include <string>
#include <vector>

namespace ails::app {

// The CPUs this process may run on (sched_getaffinity), in increasing order.
std::vector<int> usableCpus();
// Writes -20 to /proc/self/autogroup, so that the benchmark's session (and its
// children) competes with other sessions at the highest priority. Needs root;
// returns the reason on failure, empty on success.
std::string raiseAutogroupPriority();

}  // namespace ails::app

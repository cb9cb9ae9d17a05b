#include "app/Scheduling.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <sched.h>

namespace ails::app {

std::vector<int> usableCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) == 0)
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
      if (CPU_ISSET(cpu, &set)) cpus.push_back(cpu);
  if (cpus.empty()) cpus.push_back(0);
  return cpus;
}

std::string raiseAutogroupPriority() {
  std::ofstream autogroup("/proc/self/autogroup");
  if (!autogroup) return std::string("cannot open /proc/self/autogroup: ") + std::strerror(errno);
  autogroup << "-20" << std::flush;
  if (!autogroup) return std::string("cannot write /proc/self/autogroup: ") + std::strerror(errno);
  return "";
}

}  // namespace ails::app

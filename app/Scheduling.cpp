#include "app/Scheduling.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

namespace ails::app {
namespace {

const char* const kAutogroup = "/proc/self/autogroup";
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// The previous nice value as text, kept where a signal handler can write it back.
char previousNice[16];
std::size_t previousLength = 0;
struct sigaction previousActions[3];

// open and write only: it also runs in a signal handler.
int writeAutogroup(const char* text, std::size_t length) {
  const int fd = open(kAutogroup, O_WRONLY);
  if (fd < 0) return errno;
  const int error = write(fd, text, length) == static_cast<ssize_t>(length) ? 0 : errno;
  close(fd);
  return error;
}

extern "C" void restoreAndDie(int signal) {
  writeAutogroup(previousNice, previousLength);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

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

std::optional<int> autogroupNice() {
  std::ifstream in(kAutogroup);
  std::string group, word;
  int nice = 0;
  if (in >> group >> word >> nice && word == "nice") return nice;
  return std::nullopt;
}

AutogroupPriority::AutogroupPriority() {
  const auto nice = autogroupNice();
  if (!nice) {
    error_ = std::string("cannot read ") + kAutogroup;
    return;
  }
  previousLength = std::snprintf(previousNice, sizeof previousNice, "%d", *nice);
  if (const int error = writeAutogroup("-20", 3)) {
    error_ = std::string("cannot write ") + kAutogroup + ": " + std::strerror(error);
    return;
  }
  raised_ = true;
  struct sigaction action {};
  action.sa_handler = restoreAndDie;
  sigemptyset(&action.sa_mask);
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &action, &previousActions[i]);
}

AutogroupPriority::~AutogroupPriority() {
  if (!raised_) return;
  writeAutogroup(previousNice, previousLength);
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &previousActions[i], nullptr);
}

}  // namespace ails::app

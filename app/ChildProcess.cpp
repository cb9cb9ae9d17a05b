#include "app/ChildProcess.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace ails::app {
namespace {

using Clock = std::chrono::steady_clock;

// What the child sends back through the close-on-exec pipe when it cannot exec.
struct StartFailure {
  int stage;  // 0: pin to the CPU, 1: exec
  int error;
};

// Between fork and exec only async-signal-safe calls are allowed.
[[noreturn]] void becomeChild(char* const* argv, int cpu, int out, int err, int reportPipe, pid_t parent) {
  // Dies with the benchmark, even when it is killed, rather than run on unseen.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);
  if (cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    if (sched_setaffinity(0, sizeof set, &set) != 0) {
      const StartFailure failure{0, errno};
      (void)!write(reportPipe, &failure, sizeof failure);
      _exit(127);
    }
  }
  const int in = open("/dev/null", O_RDONLY);
  if (in >= 0) dup2(in, 0);
  dup2(out, 1);
  dup2(err, 2);
  execv(argv[0], argv);
  const StartFailure failure{1, errno};
  (void)!write(reportPipe, &failure, sizeof failure);
  _exit(127);
}

pid_t start(const ChildCommand& command, ChildOutcome& outcome) {
  std::vector<char*> argv;
  for (const std::string& word : command.argv) argv.push_back(const_cast<char*>(word.c_str()));
  argv.push_back(nullptr);
  const int out = open(command.stdoutPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err = open(command.stderrPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  int report[2] = {-1, -1};
  const pid_t parent = getpid();
  pid_t pid = -1;
  if (command.argv.empty())
    outcome.startError = "no command";
  else if (out < 0 || err < 0)
    outcome.startError = "cannot create " + (out < 0 ? command.stdoutPath : command.stderrPath);
  else if (pipe2(report, O_CLOEXEC) != 0)
    outcome.startError = std::string("pipe: ") + std::strerror(errno);
  else if ((pid = fork()) < 0)
    outcome.startError = std::string("fork: ") + std::strerror(errno);
  else if (pid == 0)
    becomeChild(argv.data(), command.cpu, out, err, report[1], parent);
  for (int fd : {out, err, report[1]})
    if (fd >= 0) close(fd);
  if (pid > 0) {
    StartFailure failure{};
    ssize_t got;
    while ((got = read(report[0], &failure, sizeof failure)) < 0 && errno == EINTR) {
    }
    if (got == sizeof failure) {
      outcome.startError = (failure.stage == 0 ? "cannot pin to CPU " + std::to_string(command.cpu) + ": "
                                               : "cannot run " + command.argv[0] + ": ") +
                           std::strerror(failure.error);
      waitpid(pid, nullptr, 0);
      pid = -1;
    }
  }
  if (report[0] >= 0) close(report[0]);
  outcome.started = pid > 0;
  return pid;
}

void record(ChildOutcome& outcome, int status) {
  if (WIFEXITED(status)) outcome.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) outcome.signal = WTERMSIG(status);
}

}  // namespace

std::string ChildOutcome::describe() const {
  char text[96];
  if (!started) return "not started: " + startError;
  if (timedOut)
    std::snprintf(text, sizeof text, "timed out after %.1f s", seconds);
  else if (signal)
    std::snprintf(text, sizeof text, "killed by signal %d (%s)", signal, strsignal(signal));
  else
    std::snprintf(text, sizeof text, "exit code %d", exitCode);
  return text;
}

std::vector<ChildOutcome> runTogether(const std::vector<ChildCommand>& commands) {
  std::vector<ChildOutcome> outcomes(commands.size());
  std::vector<pid_t> pids(commands.size());
  std::vector<Clock::time_point> startedAt(commands.size());
  std::size_t running = 0;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    startedAt[i] = Clock::now();
    pids[i] = start(commands[i], outcomes[i]);
    running += pids[i] > 0;
  }
  while (running > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    for (std::size_t i = 0; i < commands.size(); ++i) {
      if (pids[i] <= 0) continue;
      ChildOutcome& outcome = outcomes[i];
      int status = 0;
      const pid_t done = waitpid(pids[i], &status, WNOHANG);
      outcome.seconds = std::chrono::duration<double>(Clock::now() - startedAt[i]).count();
      if (done == 0 && outcome.seconds <= commands[i].timeoutSeconds) continue;
      if (done == 0) {
        kill(pids[i], SIGKILL);
        outcome.timedOut = true;
        while (waitpid(pids[i], &status, 0) < 0 && errno == EINTR) {
        }
      } else if (done < 0) {
        if (errno == EINTR) continue;
        outcome.startError = std::string("waitpid: ") + std::strerror(errno);
        outcome.started = false;
      }
      record(outcome, status);
      pids[i] = -1;
      --running;
    }
  }
  return outcomes;
}

std::string readFileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string firstLine(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) return line;
  return "";
}

}  // namespace ails::app

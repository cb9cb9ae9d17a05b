#pragma once
// Child processes started together, each pinned to one CPU, with their output
// in files and a deadline after which they are killed; they are also killed
// when this process dies.

#include <string>
#include <vector>

namespace ails::app {

struct ChildCommand {
  std::vector<std::string> argv;  // argv[0] is the program's path (not looked up in PATH)
  int cpu = -1;                   // pin to this CPU before exec; -1: no pinning
  double timeoutSeconds = 60;     // SIGKILL after this long
  std::string stdoutPath, stderrPath;
};

struct ChildOutcome {
  bool started = false;
  std::string startError;  // why it could not start (fork, exec, files)
  bool timedOut = false;
  int exitCode = -1;   // when it exited
  int signal = 0;      // when a signal ended it
  double seconds = 0;  // wall time from start to end
  bool succeeded() const { return started && !timedOut && signal == 0 && exitCode == 0; }
  std::string describe() const;  // "exit code 2", "killed by signal 11", "timed out after 62.0 s", ...
};

// Starts every command at once, then waits for all of them.
std::vector<ChildOutcome> runTogether(const std::vector<ChildCommand>& commands);

std::string readFileText(const std::string& path);
// The first non-empty line of a text: what a failed child said first, for error messages.
std::string firstLine(const std::string& text);

}  // namespace ails::app

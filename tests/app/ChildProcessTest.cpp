#include "app/ChildProcess.h"

#include "app/Scheduling.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

namespace ails::test {
namespace {

using namespace app;

namespace fs = std::filesystem;

ChildCommand shell(const std::string& script, const std::string& name, double timeout = 30) {
  const fs::path dir = fs::temp_directory_path();
  return {{"/bin/sh", "-c", script}, -1, timeout, (dir / (name + ".out")).string(), (dir / (name + ".err")).string()};
}

TEST(BenchChildProcess, KeepsOutputAndExitCode) {
  const ChildCommand command = shell("echo hello; echo trouble >&2; echo more >&2; exit 3", "ails-child-exit");
  const ChildOutcome outcome = runTogether({command}).front();
  EXPECT_TRUE(outcome.started);
  EXPECT_FALSE(outcome.succeeded());
  EXPECT_EQ(outcome.exitCode, 3);
  EXPECT_EQ(outcome.describe(), "exit code 3");
  EXPECT_EQ(readFileText(command.stdoutPath), "hello\n");
  EXPECT_EQ(firstLine(readFileText(command.stderrPath)), "trouble");
}

TEST(BenchChildProcess, RunsChildrenAtTheSameTime) {
  const auto start = std::chrono::steady_clock::now();
  const auto outcomes = runTogether({shell("sleep 0.5", "ails-child-a"), shell("sleep 0.5", "ails-child-b")});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(outcomes[0].succeeded() && outcomes[1].succeeded());
  EXPECT_GE(outcomes[1].seconds, 0.5);
  EXPECT_LT(seconds, 0.9);  // one after the other would take a second
}

TEST(BenchChildProcess, KillsAChildAfterItsTimeout) {
  const ChildOutcome outcome = runTogether({shell("sleep 10", "ails-child-slow", 0.2)}).front();
  EXPECT_TRUE(outcome.timedOut);
  EXPECT_FALSE(outcome.succeeded());
  EXPECT_LT(outcome.seconds, 2);
  EXPECT_EQ(outcome.describe().rfind("timed out after", 0), 0u);
}

TEST(BenchChildProcess, PinsTheChildToItsCpu) {
  const int cpu = usableCpus().back();
  ChildCommand command = shell("grep Cpus_allowed_list /proc/self/status", "ails-child-pinned");
  command.cpu = cpu;
  EXPECT_TRUE(runTogether({command}).front().succeeded());
  EXPECT_EQ(readFileText(command.stdoutPath), "Cpus_allowed_list:\t" + std::to_string(cpu) + "\n");
}

TEST(BenchChildProcess, SaysWhyAProgramDidNotStart) {
  ChildCommand command = shell("", "ails-child-missing");
  command.argv = {"/nonexistent/program"};
  const ChildOutcome outcome = runTogether({command}).front();
  EXPECT_FALSE(outcome.started);
  EXPECT_NE(outcome.describe().find("cannot run /nonexistent/program"), std::string::npos) << outcome.describe();
}

}  // namespace
}  // namespace ails::test

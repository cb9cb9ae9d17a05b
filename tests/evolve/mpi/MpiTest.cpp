// `ails evolve` under mpirun on loopback (rank 0 + 2 evaluators on this
// machine's cores): the archive equals a single-process run's, and an
// evaluator killed or stopped mid-run loses nothing, in each of the ways
// Debian's Open MPI 4.1 lets a run go on or end.

#include "tests/evolve/EvolveTestSupport.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

namespace ails::test {
namespace {

using namespace evolve;
namespace fs = std::filesystem;

std::vector<std::string> evolveArgs(const std::string& archive) { return smallEvolveCommand(archive, 150); }

std::vector<std::string> underMpirun(std::vector<std::string> mpirunOptions, const std::vector<std::string>& command) {
  // mpirun refuses root unless told twice; CI runs as root.
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  std::vector<std::string> args{MPIEXEC, "--oversubscribe", "-np", "3"};
  args.insert(args.begin() + 1, mpirunOptions.begin(), mpirunOptions.end());
  args.insert(args.end(), command.begin(), command.end());
  return args;
}

// The process of MPI rank `rank` among those whose command line names `archive`.
pid_t pidOfRank(int rank, const std::string& archive) {
  const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream cmdline(entry.path() / "cmdline"), environ(entry.path() / "environ");
    std::stringstream command, variables;
    command << cmdline.rdbuf();
    variables << environ.rdbuf();
    if (command.str().find(archive) == std::string::npos) continue;
    std::string variable;
    while (std::getline(variables, variable, '\0'))
      if (variable == wanted) return static_cast<pid_t>(std::stol(name));
  }
  return 0;
}

const std::string& reference() {
  static const std::string path = [] {
    const std::string p = freshPath("single-process.sqlite");
    std::vector<std::string> args = evolveArgs(p);
    args.insert(args.end(), {"--jobs", "2"});
    EXPECT_EQ(waitFor(spawn(args)), 0);
    return p;
  }();
  return path;
}

TEST(Mpi, ThreeRanksGiveTheArchiveOfOneProcess) {
  const std::string path = freshPath("mpi.sqlite");
  ASSERT_EQ(waitFor(spawn(underMpirun({}, evolveArgs(path)))), 0);
  const Archive archive = Archive::open(path);
  EXPECT_EQ(fingerprint(archive), fingerprint(Archive::open(reference())));
  int evaluated = 0;
  for (const auto& c : archive.candidates()) evaluated += c.fitness.has_value();
  EXPECT_GE(evaluated, 3);
}

// Kills (or stops) evaluator rank 2 once some runs are in; returns mpirun's wait status.
int disturbRankTwo(const std::string& path, const std::vector<std::string>& mpirunOptions, int signal) {
  std::vector<std::string> args = evolveArgs(path);
  args.insert(args.end(), {"--mpi-timeout", "3"});
  const pid_t mpirun = spawn(underMpirun(mpirunOptions, args));
  waitForRuns(path, 10, 60);
  const pid_t victim = pidOfRank(2, path);
  EXPECT_GT(victim, 0) << "no process of rank 2";
  if (victim > 0) ::kill(victim, signal);
  return waitFor(mpirun);
}

TEST(Mpi, WithRecoveryAKilledEvaluatorsRunsGoToTheOther) {
  const std::string path = freshPath("mpi-killed-recovery.sqlite");
  const int status = disturbRankTwo(path, {"--enable-recovery"}, SIGKILL);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "wait status " << status;
  EXPECT_EQ(fingerprint(Archive::open(path)), fingerprint(Archive::open(reference())));
}

TEST(Mpi, WithoutRecoveryAKilledEvaluatorEndsTheJobAndResumeLosesNothing) {
  const std::string path = freshPath("mpi-killed.sqlite");
  const int status = disturbRankTwo(path, {}, SIGKILL);
  ASSERT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "mpirun went on without the killed rank";
  ASSERT_FALSE(Archive::open(path).population(2)) << "the run ended before the kill";
  const auto before = Archive::open(path).allEvaluations();
  ASSERT_EQ(waitFor(spawn({AILS_BINARY, "evolve", "--resume", "--archive", path, "--instances-dir", AILS_INSTANCES_DIR,
                           "--quiet"})),
            0);
  const Archive resumed = Archive::open(path);
  EXPECT_EQ(fingerprint(resumed), fingerprint(Archive::open(reference())));
  expectKeptAsTheyWere(before, resumed.allEvaluations(), Archive::open(reference()).allEvaluations());
}

TEST(Mpi, AStoppedEvaluatorIsTimedOutAndTheRunCompletes) {
  std::string path = freshPath("mpi-stopped.sqlite");
  int status = disturbRankTwo(path, {}, SIGSTOP);
  // Debian 12's mpirun (Open MPI 4.1.4) itself sometimes dies by SIGSEGV tearing down a job
  // with a stopped rank (1 in 11 runs here): mpirun's crash, not an outcome of ours, so the
  // scenario runs once more and must then pass whole.
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGSEGV) {
    path = freshPath("mpi-stopped-again.sqlite");
    status = disturbRankTwo(path, {}, SIGSTOP);
  }
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "wait status " << status;
  EXPECT_EQ(fingerprint(Archive::open(path)), fingerprint(Archive::open(reference())));
}

TEST(Mpi, AnOtherCommandUnderMpirunLeavesTheEvaluatorsIdle) {
  const std::string solution = freshPath("solution.sol");
  const int status =
      waitFor(spawn(underMpirun({}, {AILS_BINARY, "solve", std::string(AILS_INSTANCES_DIR) + "/X-n101-k25.vrp",
                                     "--iterations", "50", "--out", solution})));
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "wait status " << status;
  EXPECT_TRUE(fs::exists(solution));
}

}  // namespace
}  // namespace ails::test

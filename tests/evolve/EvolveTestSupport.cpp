#include "tests/evolve/EvolveTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace ails::test {

using evolve::Archive;
using evolve::EvaluationRecord;

namespace fs = std::filesystem;

std::vector<std::string> smallEvolveCommand(const std::string& archive, int iterations) {
  return {AILS_BINARY,
          "evolve",
          "--archive",
          archive,
          "--instance",
          "X-n101-k25,X-n148-k46",
          "--instances-dir",
          AILS_INSTANCES_DIR,
          "--population",
          "4",
          "--generations",
          "2",
          "--offspring-per-operator",
          "2",
          "--iterations",
          std::to_string(iterations),
          "--quiet"};
}

std::string freshPath(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ails-evolve-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
  return path.string();
}

std::string fingerprint(const Archive& archive) {
  std::ostringstream out;
  for (const auto& c : archive.candidates()) {
    out << c.generation << '/' << c.slot << ' ' << c.op << ' ' << statusName(c.status) << ' ' << c.duplicateOf << ' '
        << c.probe << ' ' << (c.fitness ? std::to_string(*c.fitness) : "-") << ' ' << c.parents.size() << '\n'
        << c.source << '\n';
    for (const auto& e : archive.evaluations(c.id))
      out << "  run " << e.job << ' ' << e.result.cost << ' ' << e.result.iterations << '\n';
  }
  for (int g = 0; g <= 10; ++g)
    if (const auto members = archive.population(g)) {
      out << "population " << g << ':';
      for (long long id : *members) out << ' ' << id;
      out << '\n';
    }
  return out.str();
}

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int waitFor(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

std::size_t waitForRuns(const std::string& path, std::size_t runs, double seconds) {
  std::size_t seen = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (seen < runs && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (fs::exists(path)) try {
        seen = Archive::open(path).allEvaluations().size();
      } catch (const std::exception&) {
      }
  }
  return seen;
}

void expectKeptAsTheyWere(const std::vector<EvaluationRecord>& before, const std::vector<EvaluationRecord>& after,
                          const std::vector<EvaluationRecord>& reference) {
  const auto find = [](const std::vector<EvaluationRecord>& runs, const EvaluationRecord& r) {
    return std::find_if(runs.begin(), runs.end(),
                        [&](const auto& a) { return a.candidate == r.candidate && a.job == r.job; });
  };
  for (const auto& b : before) {
    const auto it = find(after, b);
    if (it == after.end()) {
      EXPECT_EQ(find(reference, b), reference.end()) << "run " << b.candidate << "/" << b.job << " was lost";
      continue;
    }
    EXPECT_EQ(it->result.seconds, b.result.seconds) << "run " << b.candidate << "/" << b.job << " was made again";
  }
}

}  // namespace ails::test

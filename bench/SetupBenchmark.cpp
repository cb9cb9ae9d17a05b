// What a large instance costs before the search starts: reading it, its
// neighbour lists (the k-d tree and, up to --scan-up-to nodes, the O(n^2)
// scan it replaces, checked to give the same lists), the greedy construction
// and the initial local search, as `ails solve --seed 1` does them, and the
// peak resident memory. Each instance runs in a child process of its own so
// that its peak memory is its own.
//
//   ./build/bin/setup_benchmark [--scan-up-to NODES] FILE.vrp...   (default 20001 nodes)

#include "app/ErrorReporting.h"
#include "app/Version.h"
#include "solver/AilsParams.h"
#include "solver/Construction.h"
#include "solver/CvrplibReader.h"
#include "solver/NeighbourLists.h"
#include "solver/search/LocalSearch.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace ails;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double peakResidentMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kilobytes on Linux
}

bool sameLists(const solver::NeighbourLists& a, const solver::NeighbourLists& b, int nodes) {
  return a.k() == b.k() && std::equal(a.of(0), a.of(0) + static_cast<std::size_t>(nodes) * a.k(), b.of(0));
}

// One row of the table; false when the scan and the tree disagree.
bool measure(const std::string& path, int scanUpTo) {
  const solver::AilsParams params;
  const int k = std::max(params.knnSize, params.varphi);

  auto start = Clock::now();
  const solver::Instance instance = solver::readCvrplib(path);
  const double readSeconds = secondsSince(start);

  start = Clock::now();
  const solver::NeighbourLists neighbours(instance, k, solver::NeighbourSearch::KdTree);
  const double treeSeconds = secondsSince(start);

  std::string scanCell = "-", ratioCell = "-";
  if (instance.numNodes() <= scanUpTo) {
    start = Clock::now();
    const solver::NeighbourLists scanned(instance, k, solver::NeighbourSearch::Scan);
    const double scanSeconds = secondsSince(start);
    if (!sameLists(neighbours, scanned, instance.numNodes())) {
      std::fprintf(stderr, "%s: the k-d tree's lists differ from the scan's\n", path.c_str());
      return false;
    }
    char cell[32];
    std::snprintf(cell, sizeof cell, "%.3f", scanSeconds);
    scanCell = cell;
    std::snprintf(cell, sizeof cell, "%.0fx", scanSeconds / treeSeconds);
    ratioCell = cell;
  }

  solver::Random random(1);
  solver::WorkingSolution solution(instance);
  start = Clock::now();
  solver::buildGreedySolution(solution, neighbours, random);
  const double greedySeconds = secondsSince(start);
  const double greedyCost = solution.cost();

  start = Clock::now();
  solver::LocalSearch(instance, neighbours, params).run(solution, random);
  const double searchSeconds = secondsSince(start);

  std::printf("| %s | %d | %.3f | %.3f | %s | %s | %.3f (%.0f) | %.3f (%.0f) | %.3f | %.1f |\n",
              instance.name().c_str(), instance.numNodes(), readSeconds, treeSeconds, scanCell.c_str(),
              ratioCell.c_str(), greedySeconds, greedyCost, searchSeconds, solution.cost(),
              readSeconds + treeSeconds + greedySeconds + searchSeconds, peakResidentMegabytes());
  return true;
}

}  // namespace

namespace {

int run(int argc, char** argv) {
  int scanUpTo = 20001;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--scan-up-to") == 0 && i + 1 < argc)
      scanUpTo = std::stoi(argv[++i]);
    else
      paths.emplace_back(argv[i]);
  }
  if (paths.empty()) {
    std::fprintf(stderr, "usage: setup_benchmark [--scan-up-to NODES] FILE.vrp...\n");
    return 2;
  }
  std::printf("Set-up of a search, seed 1, k = %d neighbours (seconds; cost in brackets)\n\n",
              std::max(solver::AilsParams{}.knnSize, solver::AilsParams{}.varphi));
  std::printf(
      "| instance | nodes | read | lists: k-d tree | lists: scan | scan / tree | greedy | initial local search | "
      "to the first solution | peak RSS MB |\n|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  int failures = 0;
  for (const auto& path : paths) {
    const pid_t child = fork();
    if (child < 0) {
      std::perror("fork");
      return 1;
    }
    if (child == 0) {
      bool ok = false;
      try {
        ok = measure(path, scanUpTo);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", path.c_str(), e.what());
      }
      std::fflush(stdout);
      _exit(ok ? 0 : 1);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failures;
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

// --version; an input error (a missing instance) is a message and exit 2, any other exception exit 3, never a crash.
int main(int argc, char** argv) {
  if (ails::app::printedVersion(argc, argv, "setup_benchmark")) return 0;
  return ails::app::runReportingErrors([&] { return run(argc, argv); });
}

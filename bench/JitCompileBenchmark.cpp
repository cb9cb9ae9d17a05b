// JIT compile time per shipped heuristic (lowering, optimisation, code generation,
// linking), the throughput of distinct compiles on 1 and 2 threads, and
// memory after compiling and dropping many distinct heuristics. Cold: the
// persistent cache is off unless AILS_JIT_CACHE says otherwise.
//
//   ./build/bin/jit_compile_benchmark [ROUNDS]   (default 1000 heuristics)

#include "app/ErrorReporting.h"
#include "app/Version.h"
#include "jit/Jit.h"
#include "loader/ProgramLoader.h"

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace ails;

double residentMegabytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * 4096.0 / (1024.0 * 1024.0);
}

std::string source(const std::string& name) {
  return loader::readHeuristicFile(std::string(AILS_SOURCE_DIR) + "/heuristics/" + name + ".rh");
}

std::shared_ptr<const dsl::CheckedProgram> compileFront(const std::string& text) {
  dsl::Diagnostics diagnostics;
  auto program = dsl::compileFrontEnd(dsl::SourceFile("bench.rh", text), diagnostics);
  if (!program) throw std::runtime_error("benchmark heuristic does not check");
  return program;
}

// A distinct heuristic per i: the same code with its own constant, so that
// the cache (keyed by canonical source) never shares code between them.
std::string variant(const std::string& base, int i) {
  std::string text = base;
  const auto brace = text.find('{');
  return text.insert(brace + 1, "\n    let variant_constant = " + std::to_string(i) + "\n");
}

double millisecondsToCompile(const std::string& text) {
  const auto program = compileFront(text);
  const auto start = std::chrono::steady_clock::now();
  auto code = jit::compileWithJit(program);
  const auto end = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::milli>(end - start).count();
}

// Wall time for `threads` threads to compile `perThread` distinct programs each.
double secondsToCompileInParallel(int threads, int perThread, int firstVariant, const std::vector<std::string>& names) {
  std::vector<std::string> sources;
  for (int i = 0; i < threads * perThread; ++i)
    sources.push_back(variant(source(names[i % names.size()]), firstVariant + i));
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t)
    workers.emplace_back([&, t] {
      for (int i = t; i < static_cast<int>(sources.size()); i += threads)
        if (!jit::compileWithJit(compileFront(sources[i]), std::chrono::minutes(1))->nativeEntry())
          throw std::runtime_error("no native code");
    });
  for (auto& worker : workers) worker.join();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

namespace {

int run(int argc, char** argv) {
  const int rounds = argc > 1 ? std::stoi(argv[1]) : 1000;
  std::vector<std::string> names;  // every shipped heuristic
  for (const auto& entry : std::filesystem::directory_iterator(std::string(AILS_SOURCE_DIR) + "/heuristics"))
    if (entry.path().extension() == ".rh") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  if (!std::getenv("AILS_JIT_CACHE")) setenv("AILS_JIT_CACHE", "off", 1);
  std::printf("JIT compile time (lowering + optimisation + code generation + link), 25 compiles each\n\n");
  std::printf("| heuristic | median ms | min ms | max ms |\n|---|---|---|---|\n");
  millisecondsToCompile(source("concentric"));  // start the engine outside the measurement
  std::vector<double> medians;
  for (const auto& name : names) {
    std::vector<double> times;
    for (int i = 0; i < 25; ++i) times.push_back(millisecondsToCompile(variant(source(name), i)));
    std::sort(times.begin(), times.end());
    medians.push_back(times[times.size() / 2]);
    std::printf("| %s | %.2f | %.2f | %.2f |\n", name.c_str(), medians.back(), times.front(), times.back());
  }
  std::sort(medians.begin(), medians.end());
  std::printf("\nMedian over the %zu heuristics: %.2f ms (passes: %s)\n", medians.size(), medians[medians.size() / 2],
              jit::optimisedPipeline().c_str());

  // Warm: each heuristic once into a fresh persistent cache, then loaded from it.
  const std::string previous = std::getenv("AILS_JIT_CACHE") ? std::getenv("AILS_JIT_CACHE") : "off";
  const auto directory = std::filesystem::temp_directory_path() / ("ails-jit-benchmark-" + std::to_string(::getpid()));
  setenv("AILS_JIT_CACHE", directory.c_str(), 1);
  std::vector<double> loads;
  for (const auto& name : names) {
    millisecondsToCompile(variant(source(name), 900));
    loads.push_back(millisecondsToCompile(variant(source(name), 900)));
  }
  std::sort(loads.begin(), loads.end());
  std::printf("\nFrom the persistent cache (%lld hits): median %.2f ms, max %.2f ms\n", jit::jitCacheStats().diskHits,
              loads[loads.size() / 2], loads.back());
  std::filesystem::remove_all(directory);
  setenv("AILS_JIT_CACHE", previous.c_str(), 1);

  std::printf(
      "\nParallel compile throughput: distinct programs (the heuristics above, each with its own constant)\n\n");
  std::printf("| threads | compiles | wall s | compiles/s |\n|---|---|---|---|\n");
  for (const int threads : {1, 2}) {
    const int perThread = 40;
    const double seconds = secondsToCompileInParallel(threads, perThread, 50000 + 1000 * threads, names);
    std::printf("| %d | %d | %.2f | %.1f |\n", threads, threads * perThread, seconds, threads * perThread / seconds);
  }

  std::printf("\nMemory: %d distinct heuristics compiled and dropped one after another\n\n", rounds);
  std::printf("| compiled so far | RSS MB | live in JIT |\n|---|---|---|\n");
  const double before = residentMegabytes();
  std::printf("| 0 | %.1f | %lld |\n", before, jit::jitCacheStats().live);
  for (int i = 1; i <= rounds; ++i) {
    millisecondsToCompile(variant(source(names[i % names.size()]), 100000 + i));
    if (i == rounds / 10 || i == rounds / 2 || i == rounds)
      std::printf("| %d | %.1f | %lld |\n", i, residentMegabytes(), jit::jitCacheStats().live);
  }
  return 0;
}

}  // namespace

// --version; an input error (a missing instance) is a message and exit 2, any other exception exit 3, never a crash.
int main(int argc, char** argv) {
  if (ails::app::printedVersion(argc, argv, "jit_compile_benchmark")) return 0;
  return ails::app::runReportingErrors([&] { return run(argc, argv); });
}

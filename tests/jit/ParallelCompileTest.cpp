// Distinct programs compiled from several threads at once each run as the
// interpreter runs them: no compile sees another's module, context, target
// machine or code.

#include "jit/Jit.h"
#include "tests/dsl/DslTestSupport.h"
#include "tests/dsl/ProgramGenerator.h"

#include <gtest/gtest.h>

#include <barrier>
#include <thread>

namespace ails::test {
namespace {

constexpr int kThreads = 4;
constexpr int kProgramsPerThread = 12;

// What the JIT's native code computes for `program`: null when it did not get native code.
std::optional<RunRecord> runNative(const std::shared_ptr<const dsl::CheckedProgram>& program,
                                   const solver::StartingState& state, int omega, std::uint64_t seed) {
  auto code = jit::compileWithJit(program, std::chrono::minutes(5));
  if (!code->nativeEntry()) return std::nullopt;
  const auto params = loader::bindParameters(program->program, {}, "test");
  dsl::DslRuin ruin(program, std::move(code), params, 20'000, program->program.name);
  solver::Random random(seed);
  solver::SelectionBuffer selected;
  ruin.select(state.view(), omega, random, selected);
  const dsl::RunOutcome outcome = ruin.lastOutcome();
  return RunRecord{outcome.status, outcome.site, outcome.fuelUsed, selected.toVector(), random.next()};
}

TEST(ParallelCompileTest, DistinctProgramsCompiledAtOnceEachRunAsTheInterpreterRunsThem) {
  static const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  std::barrier start(kThreads);
  std::vector<std::vector<std::string>> problems(kThreads);
  std::vector<int> compared(kThreads, 0);
  const auto before = jit::jitCacheStats();
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      for (int i = 0; i < kProgramsPerThread; ++i) {
        const std::uint64_t seed = 7000 + t * kProgramsPerThread + i;
        const std::string source = generateProgram(seed);
        const auto program = compileText(source);
        if (!program) {
          problems[t].push_back("does not check:\n" + source);
          continue;
        }
        const int omega = 5 + static_cast<int>(seed % 40);
        const auto native = runNative(program, state, omega, seed);
        const RunRecord reference = runOn(program, loader::Backend::Interpreter, state, omega, seed, 20'000);
        if (!native)
          problems[t].push_back("no native code for program " + std::to_string(seed));
        else if (!(*native == reference))
          problems[t].push_back("program " + std::to_string(seed) + "\ninterpreter: " + describe(reference) +
                                "\njit:         " + describe(*native) + "\n" + source);
        ++compared[t];
      }
    });
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(compared[t], kProgramsPerThread);
    for (const auto& problem : problems[t]) ADD_FAILURE() << problem;
  }
  EXPECT_EQ(jit::jitCacheStats().compilations, before.compilations + kThreads * kProgramsPerThread)
      << "each distinct program is compiled once";
}

}  // namespace
}  // namespace ails::test

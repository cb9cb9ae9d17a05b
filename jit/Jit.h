#pragma once
// The LLVM ORC JIT back end. One LLJIT per process; generated code links only
// against an allow-list of runtime symbols (dsl/Runtime.h) given as absolute
// symbols, never against the process. Each compiled heuristic lives under its
// own resource tracker and is freed when the last user drops it; a cache keyed
// by canonical source shares code between identical heuristics, and a
// persistent cache of object files (ObjectCache.h) between processes.

#include "dsl/Executable.h"
#include "dsl/Frontend.h"
#include "jit/CompileTier.h"

#include <chrono>
#include <memory>
#include <string>

namespace ails::jit {

// The default wait for a compile. Every program within the front end's limits
// compiles well within it (CompileTier.h); a machine loaded enough to miss it
// gets the interpreter, which computes the same selections.
constexpr std::chrono::milliseconds kCompileDeadline{2000};

// The runnable form: native code, or the interpreter when the program is too
// large to compile (CompileTier.h) or the compile did not finish within
// `deadline` (it finishes in the background and is dropped).
// Throws std::runtime_error if LLVM fails.
std::unique_ptr<dsl::Executable> compileWithJit(std::shared_ptr<const dsl::CheckedProgram> program,
                                                std::chrono::milliseconds deadline = kCompileDeadline);

// The optimised LLVM IR of the program, as the JIT compiles it (the tier CompileTier.h picks).
std::string optimisedIr(const dsl::CheckedProgram& program);

// Compiles and links raw IR text in the heuristics' sandbox and drops it
// again: the error LLVM reports, or empty when `function` linked. The sandbox
// test uses it to show that code calling anything outside the runtime ABI
// (puts, abort, ...) cannot link.
std::string linkInSandbox(const std::string& irText, const std::string& function);

// The optimised tier's pass pipeline, as benchmarks report it (jit/TieredOptimiser.h).
std::string optimisedPipeline();

struct JitCacheStats {
  long long compilations = 0;    // distinct programs compiled
  long long hits = 0;            // requests served by already compiled code
  long long live = 0;            // compiled programs currently in memory
  long long interpreted = 0;     // programs too large to compile, run by the interpreter
  long long deadlineMisses = 0;  // requests that got the interpreter because the compile was late
  long long diskHits = 0;        // compilations served by the persistent cache (ObjectCache.h), not compiled
  long long diskStores = 0;      // objects written to the persistent cache
};
JitCacheStats jitCacheStats();

}  // namespace ails::jit

#pragma once
// The LLVM ORC JIT back end. One LLJIT per process; generated code links only
// against an allow-list of runtime symbols (dsl/Runtime.h) given as absolute
// symbols, never against the process. Each compiled heuristic lives under its
// own resource tracker and is freed when the last user drops it; a cache keyed
// by canonical source shares code between identical heuristics.

#include "dsl/Executable.h"
#include "dsl/Frontend.h"

#include <memory>
#include <string>

namespace ails::jit {

// The runnable form, or an exception (std::runtime_error) if LLVM fails.
std::unique_ptr<dsl::Executable> compileWithJit(std::shared_ptr<const dsl::CheckedProgram> program);

// The optimised (O2) LLVM IR of the program, as the JIT compiles it.
std::string optimisedIr(const dsl::CheckedProgram& program);

// Compiles and links raw IR text in the heuristics' sandbox and drops it
// again: the error LLVM reports, or empty when `function` linked. The sandbox
// test uses it to show that code calling anything outside the runtime ABI
// (puts, abort, ...) cannot link.
std::string linkInSandbox(const std::string& irText, const std::string& function);

struct JitCacheStats {
  long long compilations = 0;  // distinct programs compiled
  long long hits = 0;          // requests served by already compiled code
  long long live = 0;          // compiled programs currently in memory
};
JitCacheStats jitCacheStats();

}  // namespace ails::jit

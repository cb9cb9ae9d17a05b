#pragma once
// One side of a side-by-side comparison, `ails bench --arm NAME=SPEC`:
//   NAME=ails2:DIR         AILS-II (Java) through DIR/run.sh
//   NAME=solve[:ARGS]      this project's `ails solve`, with ARGS added to its command line
//   NAME=build:PATH[:ARGS] `PATH solve` of another build of `ails` (another commit, say), as solve
// ARGS are words split at blanks, with '...' and "..." quoting as in a shell.

#include <string>
#include <vector>

namespace ails::app {

struct ArmSpec {
  enum class Kind { Ails2, Solve };
  std::string name;
  Kind kind = Kind::Solve;
  std::string ails2Dir;                // Ails2: the folder of run.sh
  std::vector<std::string> solveArgs;  // Solve: extra `ails solve` arguments
  std::string executable;              // Solve: the `ails` binary, empty for the one running
  std::string spec;                    // SPEC as given, for titles
};

// Throws InputError for a bad name, an unknown kind, a build without a path, or solve arguments that
// set what the harness sets itself (--time, --iterations, --seed, --out, --json).
ArmSpec parseArmSpec(const std::string& nameEqualsSpec);
// Also rejects two arms of the same name.
std::vector<ArmSpec> parseArmSpecs(const std::vector<std::string>& texts);
// Shell-like word splitting; throws InputError for an unclosed quote.
std::vector<std::string> splitWords(const std::string& text);

}  // namespace ails::app

#pragma once
// Turns a `--ruin` value into a heuristic: a built-in name, or a .rh file with
// optional parameter settings ("en.rh:step=10,other=1") compiled by the JIT or
// run by the interpreter. Diagnostics of a bad file become an InputError that
// carries them all.

#include "dsl/DslRuin.h"
#include "dsl/Executable.h"
#include "dsl/Frontend.h"
#include "solver/RuinHeuristic.h"

#include <memory>
#include <string>
#include <vector>

namespace ails::app {

enum class Backend { Jit, Interpreter };

// "auto" (the JIT when built in, else the interpreter), "jit" or "interp";
// throws InputError otherwise, or for "jit" when the JIT is not built in.
Backend parseBackend(const std::string& name);
bool jitAvailable();

struct RuinSpec {
  std::string path;
  std::vector<std::string> assignments;  // name=value
};
bool isDslRuin(const std::string& value);  // a path ending in .rh, with or without settings
RuinSpec parseRuinSpec(const std::string& value);

// The text of a .rh file, read up to one byte past the size limit so that the
// front end can say the file is too large.
std::string readHeuristicFile(const std::string& path);
// Reads and checks a .rh file; throws InputError with the rendered diagnostics.
std::shared_ptr<const dsl::CheckedProgram> loadProgram(const std::string& path);
std::unique_ptr<dsl::Executable> makeExecutable(std::shared_ptr<const dsl::CheckedProgram> program, Backend backend);
std::unique_ptr<dsl::DslRuin> loadDslRuin(const std::string& value, Backend backend, std::int64_t fuel);

}  // namespace ails::app

#pragma once
// A checked .rh program made runnable: by the JIT or the interpreter, and as
// a solver ruin heuristic from a `--ruin` value ("en.rh:step=10,other=1").

#include "dsl/DslRuin.h"
#include "dsl/Executable.h"
#include "dsl/Frontend.h"
#include "loader/Backend.h"

#include <cstdint>
#include <memory>
#include <string>

namespace ails::loader {

std::unique_ptr<dsl::Executable> makeExecutable(std::shared_ptr<const dsl::CheckedProgram> program, Backend backend);

// Reads, checks and compiles the file a `--ruin` value names and binds its
// parameter settings; throws solver::InputError with the diagnostics.
std::unique_ptr<dsl::DslRuin> loadDslRuin(const std::string& value, Backend backend, std::int64_t fuel);

}  // namespace ails::loader

#pragma once
// The reference interpreter: walks the checked tree. It defines the
// language's semantics; the JIT is tested against it.

#include "dsl/Executable.h"
#include "dsl/Frontend.h"

#include <memory>

namespace ails::dsl {

std::unique_ptr<Executable> makeInterpreter(std::shared_ptr<const CheckedProgram> program);

}  // namespace ails::dsl

#pragma once
// The LLVM side of the compile tiers (CompileTier.h): each tier's pass
// pipeline and code generation level.

#include "jit/CompileTier.h"

#include <llvm/IR/Module.h>
#include <llvm/Target/TargetMachine.h>

#include <string>

namespace ails::jit {

// The optimised tier's pass pipeline: a short list of function passes, or
// for measurements the one in $AILS_JIT_PASSES ("O1", "O2" or a pipeline in
// opt's -passes syntax). Part of the persistent cache's key.
std::string optimisedPasses();
// Runs the pass pipeline of a compiled tier. Throws std::runtime_error if
// $AILS_JIT_PASSES does not parse.
void optimiseForTier(llvm::Module& module, llvm::TargetMachine* machine, CompileTier tier);
// The code generation level of a compiled tier (None selects instructions with FastISel).
llvm::CodeGenOpt::Level codeGenLevel(CompileTier tier);

}  // namespace ails::jit

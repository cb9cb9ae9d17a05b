#pragma once
// The LLVM side of the compile tiers (CompileTier.h): the tier's pass
// pipeline, and the mark that tells code generation which target machine to use.

#include "jit/CompileTier.h"

#include <llvm/IR/Module.h>
#include <llvm/Target/TargetMachine.h>

namespace ails::jit {

// Runs the pass pipeline of a compiled tier and marks the module for its code generator.
void optimiseForTier(llvm::Module& module, llvm::TargetMachine* machine, CompileTier tier);
// The tier optimiseForTier marked the module with.
CompileTier markedTier(const llvm::Module& module);

}  // namespace ails::jit

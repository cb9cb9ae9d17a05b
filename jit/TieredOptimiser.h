#pragma once
// The LLVM side of the compile tiers (CompileTier.h): each tier's pass
// pipeline and code generation level.

#include "jit/CompileTier.h"

#include <llvm/IR/Module.h>
#include <llvm/Target/TargetMachine.h>

namespace ails::jit {

// Runs the pass pipeline of a compiled tier.
void optimiseForTier(llvm::Module& module, llvm::TargetMachine* machine, CompileTier tier);
// The code generation level of a compiled tier (None selects instructions with FastISel).
llvm::CodeGenOpt::Level codeGenLevel(CompileTier tier);

}  // namespace ails::jit

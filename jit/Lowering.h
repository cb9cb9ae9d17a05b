#pragma once
// Lowers a checked .rh program to LLVM IR: one function of the type
// dsl::NativeEntry (the per-call values in registers, the selection written
// into the caller's buffer, {count, status} returned) whose every runtime check (fuel on back edges,
// array bounds, conversions, depot queries) is explicit, and whose hot
// queries (distance, neighbour lists, next/prev, demand, selection flags)
// are loads from the solver's flat arrays. Semantics are the interpreter's
// (dsl/Interpreter.cpp); the differential tests hold the two together.

#include "dsl/Frontend.h"

#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>

#include <memory>
#include <string>

namespace ails::jit {

// Inline draws the random stream in generated code (xoshiro256** and a
// 128-bit multiply-shift); Compact calls the runtime for each draw, which keeps
// large programs small and within what FastISel selects (CompileTier.h).
enum class LoweringStyle { Inline, Compact };

std::unique_ptr<llvm::Module> lowerToIr(const dsl::CheckedProgram& program, const std::string& functionName,
                                        llvm::LLVMContext& context, LoweringStyle style = LoweringStyle::Inline);

}  // namespace ails::jit

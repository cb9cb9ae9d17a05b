#pragma once
// Object code for one program, made on the calling thread: lowering, the
// tier's pass pipeline and code generation, each compile with its own
// LLVMContext and its own target machine (a pool hands them out and takes
// them back), so that any number of compiles run in parallel without a lock.

#include "dsl/Frontend.h"
#include "jit/CompileTier.h"

#include <llvm/ExecutionEngine/Orc/JITTargetMachineBuilder.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Target/TargetMachine.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace ails::jit {

// The symbol of the heuristic's entry in every object file (each program is
// linked into a JITDylib of its own, so that the name never clashes).
constexpr const char* kEntrySymbol = "ails_rh_entry";

class CodeGenerator {
 public:
  explicit CodeGenerator(llvm::orc::JITTargetMachineBuilder builder);

  // An ELF object defining kEntrySymbol. Throws std::runtime_error if LLVM fails.
  std::unique_ptr<llvm::MemoryBuffer> objectFile(const dsl::CheckedProgram& program, CompileTier tier);
  // The optimised IR of `tier` (the interpreted tier: lowered, not optimised).
  std::string optimisedIr(const dsl::CheckedProgram& program, CompileTier tier);
  // What the object code depends on besides the source: LLVM's version, the host CPU and its features.
  std::string targetDescription() const;

 private:
  class Lease;
  std::unique_ptr<llvm::TargetMachine> take(CompileTier tier);
  void giveBack(CompileTier tier, std::unique_ptr<llvm::TargetMachine> machine);
  std::unique_ptr<llvm::Module> lowerAndOptimise(const dsl::CheckedProgram& program, const std::string& name,
                                                 llvm::LLVMContext& context, CompileTier tier,
                                                 llvm::TargetMachine& machine);

  llvm::orc::JITTargetMachineBuilder builder_;
  std::mutex poolMutex_;  // only around the pools
  std::vector<std::unique_ptr<llvm::TargetMachine>> optimising_, fast_;
};

}  // namespace ails::jit

#include "jit/CodeGenerator.h"

#include "jit/LlvmError.h"
#include "jit/Lowering.h"
#include "jit/TieredOptimiser.h"

#include <llvm/Config/llvm-config.h>
#include <llvm/ExecutionEngine/Orc/CompileUtils.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/Support/raw_ostream.h>

#include <stdexcept>

namespace ails::jit {

// A target machine for the length of one compile.
class CodeGenerator::Lease {
 public:
  Lease(CodeGenerator& owner, CompileTier tier) : owner_(owner), tier_(tier), machine_(owner.take(tier)) {}
  ~Lease() { owner_.giveBack(tier_, std::move(machine_)); }
  llvm::TargetMachine& operator*() { return *machine_; }

 private:
  CodeGenerator& owner_;
  CompileTier tier_;
  std::unique_ptr<llvm::TargetMachine> machine_;
};

CodeGenerator::CodeGenerator(llvm::orc::JITTargetMachineBuilder builder) : builder_(std::move(builder)) {}

std::unique_ptr<llvm::TargetMachine> CodeGenerator::take(CompileTier tier) {
  {
    std::lock_guard lock(poolMutex_);
    auto& pool = tier == CompileTier::Fast ? fast_ : optimising_;
    if (!pool.empty()) {
      auto machine = std::move(pool.back());
      pool.pop_back();
      return machine;
    }
  }
  llvm::orc::JITTargetMachineBuilder builder = builder_;
  const llvm::CodeGenOpt::Level level = codeGenLevel(tier);
  builder.setCodeGenOptLevel(level);
  auto machine = builder.createTargetMachine();
  if (!machine) throw std::runtime_error("JIT: target machine: " + describe(machine.takeError()));
  // Without this, CodeGenOpt::None still selects instructions through the SelectionDAG.
  if (level == llvm::CodeGenOpt::None) (*machine)->setO0WantsFastISel(true);
  return std::move(*machine);
}

void CodeGenerator::giveBack(CompileTier tier, std::unique_ptr<llvm::TargetMachine> machine) {
  std::lock_guard lock(poolMutex_);
  (tier == CompileTier::Fast ? fast_ : optimising_).push_back(std::move(machine));
}

std::unique_ptr<llvm::Module> CodeGenerator::lowerAndOptimise(const dsl::CheckedProgram& program,
                                                              const std::string& name, llvm::LLVMContext& context,
                                                              CompileTier tier, llvm::TargetMachine& machine) {
  auto module = lowerToIr(program, name, context,
                          tier == CompileTier::Optimised ? LoweringStyle::Inline : LoweringStyle::Compact);
  module->setDataLayout(machine.createDataLayout());
  module->setTargetTriple(machine.getTargetTriple().str());
  if (tier != CompileTier::Interpreted) optimiseForTier(*module, &machine, tier);
  return module;
}

std::unique_ptr<llvm::MemoryBuffer> CodeGenerator::objectFile(const dsl::CheckedProgram& program, CompileTier tier) {
  Lease machine(*this, tier);
  llvm::LLVMContext context;
  context.setDiscardValueNames(true);  // names cost compile time and only `ails-dsl ir` shows them
  auto module = lowerAndOptimise(program, kEntrySymbol, context, tier, *machine);
  auto object = llvm::orc::SimpleCompiler(*machine)(*module);
  if (!object) throw std::runtime_error("JIT: code generation: " + describe(object.takeError()));
  return std::move(*object);
}

std::string CodeGenerator::optimisedIr(const dsl::CheckedProgram& program, CompileTier tier) {
  Lease machine(*this, tier == CompileTier::Interpreted ? CompileTier::Optimised : tier);
  llvm::LLVMContext context;
  // A dot cannot occur in a runtime symbol, so no heuristic's name (`exp`, say) can clash with one.
  auto module = lowerAndOptimise(program, "heuristic." + program.program.name, context, tier, *machine);
  std::string text;
  llvm::raw_string_ostream out(text);
  module->print(out, nullptr);
  return text;
}

std::string CodeGenerator::targetDescription() const {
  std::string features;
  for (const auto& feature : builder_.getFeatures().getFeatures()) features += feature + ",";
  return std::string("llvm ") + LLVM_VERSION_STRING + "; " + builder_.getTargetTriple().str() + "; " +
         builder_.getCPU() + "; " + features;
}

}  // namespace ails::jit

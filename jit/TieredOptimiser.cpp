#include "jit/TieredOptimiser.h"

#include <llvm/IR/Constants.h>
#include <llvm/IR/PassManager.h>
#include <llvm/Passes/PassBuilder.h>
#include <llvm/Transforms/Utils/Mem2Reg.h>

namespace ails::jit {

void optimiseForTier(llvm::Module& module, llvm::TargetMachine* machine, CompileTier tier) {
  llvm::LoopAnalysisManager loops;
  llvm::FunctionAnalysisManager functions;
  llvm::CGSCCAnalysisManager cgscc;
  llvm::ModuleAnalysisManager modules;
  llvm::PassBuilder builder(machine);
  builder.registerModuleAnalyses(modules);
  builder.registerCGSCCAnalyses(cgscc);
  builder.registerFunctionAnalyses(functions);
  builder.registerLoopAnalyses(loops);
  builder.crossRegisterProxies(loops, functions, cgscc, modules);
  if (tier == CompileTier::Optimised) {
    builder.buildPerModuleDefaultPipeline(llvm::OptimizationLevel::O2).run(module, modules);
    return;
  }
  llvm::FunctionPassManager promote;
  promote.addPass(llvm::PromotePass());
  llvm::ModulePassManager pipeline;
  pipeline.addPass(llvm::createModuleToFunctionPassAdaptor(std::move(promote)));
  pipeline.run(module, modules);
}

llvm::CodeGenOpt::Level codeGenLevel(CompileTier tier) {
  return tier == CompileTier::Fast ? llvm::CodeGenOpt::None : llvm::CodeGenOpt::Default;
}

}  // namespace ails::jit

#include "jit/TieredOptimiser.h"

#include <llvm/IR/PassManager.h>
#include <llvm/Passes/PassBuilder.h>
#include <llvm/Support/raw_ostream.h>
#include <llvm/Transforms/InstCombine/InstCombine.h>
#include <llvm/Transforms/Scalar/EarlyCSE.h>
#include <llvm/Transforms/Scalar/SROA.h>
#include <llvm/Transforms/Scalar/SimplifyCFG.h>
#include <llvm/Transforms/Utils/Mem2Reg.h>

#include <cstdlib>
#include <stdexcept>

namespace ails::jit {
namespace {

// The optimised tier's passes: registers for the slots, redundant loads and
// the checks' arithmetic folded, the blocks merged. Measured against O1 and O2
// (jit/README.md): as fast at run time on concentric and sequential, at a
// fifth to a tenth of O2's optimisation time, with no more code to generate.
constexpr const char* kOptimisedPasses = "function(sroa,early-cse,instcombine,simplifycfg)";

void runOptimisedPasses(llvm::PassBuilder& builder, llvm::Module& module, llvm::ModuleAnalysisManager& modules) {
  const std::string passes = optimisedPasses();
  if (passes == "O1" || passes == "O2") {
    const auto level = passes == "O1" ? llvm::OptimizationLevel::O1 : llvm::OptimizationLevel::O2;
    builder.buildPerModuleDefaultPipeline(level).run(module, modules);
    return;
  }
  llvm::ModulePassManager pipeline;
  if (passes == kOptimisedPasses) {
    llvm::FunctionPassManager functions;
    functions.addPass(llvm::SROAPass(llvm::SROAOptions::PreserveCFG));
    functions.addPass(llvm::EarlyCSEPass());
    functions.addPass(llvm::InstCombinePass());
    functions.addPass(llvm::SimplifyCFGPass());
    pipeline.addPass(llvm::createModuleToFunctionPassAdaptor(std::move(functions)));
  } else if (auto error = builder.parsePassPipeline(pipeline, passes)) {
    llvm::consumeError(std::move(error));
    throw std::runtime_error("JIT: AILS_JIT_PASSES is not a pass pipeline: " + passes);
  }
  pipeline.run(module, modules);
}

}  // namespace

std::string optimisedPasses() {
  const char* chosen = std::getenv("AILS_JIT_PASSES");
  return chosen && *chosen ? chosen : kOptimisedPasses;
}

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
    runOptimisedPasses(builder, module, modules);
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

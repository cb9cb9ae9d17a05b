#include "jit/Jit.h"

#include "jit/Lowering.h"

#include <llvm/ExecutionEngine/Orc/LLJIT.h>
#include <llvm/ExecutionEngine/Orc/ThreadSafeModule.h>
#include <llvm/IRReader/IRReader.h>
#include <llvm/Passes/PassBuilder.h>
#include <llvm/Support/SourceMgr.h>
#include <llvm/Support/TargetSelect.h>
#include <llvm/Support/raw_ostream.h>
#include <llvm/Target/TargetMachine.h>

#include <cstring>
#include <mutex>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace ails::jit {
namespace {

std::string describe(llvm::Error error) {
  std::string text;
  llvm::raw_string_ostream out(text);
  out << error;
  return text;
}

template <class T>
T orThrow(llvm::Expected<T> value, const char* what) {
  if (!value) throw std::runtime_error(std::string(what) + ": " + describe(value.takeError()));
  return std::move(*value);
}

// The only symbols generated code can reach. The mem* functions are here
// because LLVM's optimiser may turn loops into calls to them.
llvm::orc::SymbolMap runtimeSymbols(llvm::orc::LLJIT& jit) {
  llvm::orc::SymbolMap map;
  const auto add = [&](const char* name, auto* function) {
    map[jit.mangleAndIntern(name)] = llvm::JITEvaluatedSymbol(
        llvm::pointerToJITTargetAddress(function), llvm::JITSymbolFlags::Exported | llvm::JITSymbolFlags::Callable);
  };
  add("ails_rh_random_int", &dsl::ails_rh_random_int);
  add("ails_rh_dist_computed", &dsl::ails_rh_dist_computed);
  add("ails_rh_offer", &dsl::ails_rh_offer);
  add("ails_rh_select_best", &dsl::ails_rh_select_best);
  add("ails_rh_fill", &dsl::ails_rh_fill);
  add("ails_rh_exp", &dsl::ails_rh_exp);
  add("ails_rh_log", &dsl::ails_rh_log);
  add("ails_rh_pow", &dsl::ails_rh_pow);
  add("ails_rh_atan2", &dsl::ails_rh_atan2);
  add("ails_rh_floor", &dsl::ails_rh_floor);
  add("ails_rh_ceil", &dsl::ails_rh_ceil);
  add("memset", &std::memset);
  add("memcpy", &std::memcpy);
  add("memmove", &std::memmove);
  return map;
}

void optimise(llvm::Module& module, llvm::TargetMachine* machine) {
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
  builder.buildPerModuleDefaultPipeline(llvm::OptimizationLevel::O2).run(module, modules);
}

class CompiledCode;

class Engine {
 public:
  static Engine& instance() {
    static Engine engine;
    return engine;
  }

  std::shared_ptr<CompiledCode> get(const std::shared_ptr<const dsl::CheckedProgram>& program);

  JitCacheStats stats() {
    std::lock_guard lock(mutex_);
    return stats_;
  }
  void release(llvm::orc::ResourceTrackerSP tracker);

  std::string optimisedIrText(const dsl::CheckedProgram& program) {
    std::lock_guard lock(mutex_);
    llvm::LLVMContext context;
    auto module = lowerAndOptimise(program, "ails_rh_" + program.program.name, context);
    std::string text;
    llvm::raw_string_ostream out(text);
    module->print(out, nullptr);
    return text;
  }

  // The sandbox test's entry (jit::linkInSandbox).
  std::string linkRaw(const std::string& irText, const std::string& function) {
    auto context = std::make_unique<llvm::LLVMContext>();
    llvm::SMDiagnostic parseError;
    auto module = llvm::parseIR(llvm::MemoryBufferRef(irText, "sandbox-test"), parseError, *context);
    if (!module) return "IR does not parse: " + parseError.getMessage().str();
    module->setDataLayout(jit_->getDataLayout());
    std::lock_guard lock(mutex_);
    llvm::orc::JITDylib& dylib = jit_->getMainJITDylib();
    auto tracker = dylib.createResourceTracker();
    std::string problem;
    if (auto error = jit_->addIRModule(tracker, llvm::orc::ThreadSafeModule(std::move(module), std::move(context))))
      problem = describe(std::move(error));
    else if (auto address = jit_->lookup(dylib, function); !address)
      problem = takeSessionErrors() + describe(address.takeError());
    if (auto error = tracker->remove()) llvm::consumeError(std::move(error));
    return problem;
  }

 private:
  // Under mutex_: the target machine is shared.
  std::unique_ptr<llvm::Module> lowerAndOptimise(const dsl::CheckedProgram& program, const std::string& name,
                                                 llvm::LLVMContext& context) {
    auto module = lowerToIr(program, name, context);
    module->setDataLayout(jit_->getDataLayout());
    module->setTargetTriple(jit_->getTargetTriple().str());
    optimise(*module, machine_.get());
    return module;
  }

  Engine() {
    llvm::InitializeNativeTarget();
    llvm::InitializeNativeTargetAsmPrinter();
    auto machineBuilder = orThrow(llvm::orc::JITTargetMachineBuilder::detectHost(), "JIT: host detection");
    machineBuilder.setCodeGenOptLevel(llvm::CodeGenOpt::Default);
    machine_ = orThrow(machineBuilder.createTargetMachine(), "JIT: target machine");
    jit_ = orThrow(llvm::orc::LLJITBuilder().setJITTargetMachineBuilder(machineBuilder).create(), "JIT: LLJIT");
    if (auto error = jit_->getMainJITDylib().define(llvm::orc::absoluteSymbols(runtimeSymbols(*jit_))))
      throw std::runtime_error("JIT: runtime symbols: " + describe(std::move(error)));
    // Link errors (a missing symbol, say) are reported to the session, not
    // returned; keep them for the message of the failing call.
    jit_->getExecutionSession().setErrorReporter(
        [this](llvm::Error error) { sessionErrors_ += describe(std::move(error)) + "; "; });
  }

  // Under mutex_: the session errors since the last call.
  std::string takeSessionErrors() { return std::exchange(sessionErrors_, {}); }

  std::unique_ptr<llvm::TargetMachine> machine_;
  std::unique_ptr<llvm::orc::LLJIT> jit_;
  std::mutex mutex_;
  std::string sessionErrors_;
  std::unordered_map<std::string, std::weak_ptr<CompiledCode>> cache_;
  long long counter_ = 0;
  JitCacheStats stats_;
};

// Machine code for one program; its memory goes back to LLVM when the last
// heuristic using it is dropped.
class CompiledCode {
 public:
  CompiledCode(llvm::orc::ResourceTrackerSP tracker, dsl::NativeEntry entry)
      : tracker_(std::move(tracker)), entry_(entry) {}
  ~CompiledCode() { Engine::instance().release(std::move(tracker_)); }
  dsl::NativeEntry entry() const { return entry_; }

 private:
  llvm::orc::ResourceTrackerSP tracker_;
  dsl::NativeEntry entry_;
};

std::shared_ptr<CompiledCode> Engine::get(const std::shared_ptr<const dsl::CheckedProgram>& program) {
  std::lock_guard lock(mutex_);
  // Forget entries whose code is gone, so that the cache does not grow with
  // every heuristic an evolution run ever compiled.
  if (cache_.size() > 64)
    for (auto it = cache_.begin(); it != cache_.end();) it = it->second.expired() ? cache_.erase(it) : std::next(it);
  if (auto cached = cache_[program->canonical].lock()) {
    ++stats_.hits;
    return cached;
  }
  const std::string name = "ails_rh_heuristic_" + std::to_string(counter_++);
  auto context = std::make_unique<llvm::LLVMContext>();
  auto module = lowerAndOptimise(*program, name, *context);
  llvm::orc::JITDylib& dylib = jit_->getMainJITDylib();
  auto tracker = dylib.createResourceTracker();
  if (auto error = jit_->addIRModule(tracker, llvm::orc::ThreadSafeModule(std::move(module), std::move(context))))
    throw std::runtime_error("JIT: adding module: " + describe(std::move(error)));
  auto address = jit_->lookup(dylib, name);
  if (!address) {
    const std::string why = takeSessionErrors() + describe(address.takeError());
    if (auto error = tracker->remove()) llvm::consumeError(std::move(error));
    throw std::runtime_error("JIT: linking " + name + ": " + why);
  }
  auto code = std::make_shared<CompiledCode>(tracker, address->toPtr<dsl::NativeEntry>());
  cache_[program->canonical] = code;
  ++stats_.compilations;
  ++stats_.live;
  return code;
}

void Engine::release(llvm::orc::ResourceTrackerSP tracker) {
  std::lock_guard lock(mutex_);
  --stats_.live;
  if (auto error = tracker->remove()) llvm::consumeError(std::move(error));
}

class JitHeuristic : public dsl::Executable {
 public:
  JitHeuristic(std::shared_ptr<const dsl::CheckedProgram> program, std::shared_ptr<CompiledCode> code)
      : program_(std::move(program)), code_(std::move(code)), entry_(code_->entry()) {}
  void run(dsl::RhContext& ctx) override { entry_(&ctx); }
  dsl::NativeEntry nativeEntry() const override { return entry_; }

 private:
  std::shared_ptr<const dsl::CheckedProgram> program_;
  std::shared_ptr<CompiledCode> code_;
  dsl::NativeEntry entry_;
};

}  // namespace

std::unique_ptr<dsl::Executable> compileWithJit(std::shared_ptr<const dsl::CheckedProgram> program) {
  auto code = Engine::instance().get(program);
  return std::make_unique<JitHeuristic>(std::move(program), std::move(code));
}

std::string optimisedIr(const dsl::CheckedProgram& program) { return Engine::instance().optimisedIrText(program); }

std::string linkInSandbox(const std::string& irText, const std::string& function) {
  return Engine::instance().linkRaw(irText, function);
}

JitCacheStats jitCacheStats() { return Engine::instance().stats(); }

}  // namespace ails::jit

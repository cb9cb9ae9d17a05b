#include "jit/Jit.h"

#include "dsl/Interpreter.h"
#include "jit/CodeGenerator.h"
#include "jit/LlvmError.h"
#include "jit/ObjectCache.h"
#include "jit/TieredOptimiser.h"

#include <llvm/ExecutionEngine/Orc/LLJIT.h>
#include <llvm/ExecutionEngine/Orc/ThreadSafeModule.h>
#include <llvm/IRReader/IRReader.h>
#include <llvm/Support/SourceMgr.h>
#include <llvm/Support/TargetSelect.h>
#include <llvm/Support/raw_ostream.h>

#include <atomic>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_map>
#include <utility>

namespace ails::jit {
namespace {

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
  add("ails_rh_random_below", &dsl::ails_rh_random_below);
  add("ails_rh_random_int", &dsl::ails_rh_random_int);
  add("ails_rh_random_float", &dsl::ails_rh_random_float);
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
  add("ails_rh_sin", &dsl::ails_rh_sin);
  add("ails_rh_cos", &dsl::ails_rh_cos);
  add("ails_rh_tan", &dsl::ails_rh_tan);
  add("ails_rh_fill_routes", &dsl::ails_rh_fill_routes);
  add("ails_rh_fill_array", &dsl::ails_rh_fill_array);
  add("ails_rh_random_unselected", &dsl::ails_rh_random_unselected);
  add("ails_rh_route_centroid", &dsl::ails_rh_route_centroid);
  add("memset", &std::memset);
  add("memcpy", &std::memcpy);
  add("memmove", &std::memmove);
  return map;
}

// A compile that may outlive the caller's wait (compileWithJit's deadline).
struct PendingCompile {
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::shared_ptr<class CompiledCode> code;
  std::exception_ptr error;
};

class CompiledCode;

// The process's JIT. Compiles run on their own threads and in parallel: code
// generation has its own context and target machine per compile
// (CodeGenerator), linking is ORC's, which is thread-safe; mutex_ guards only
// the maps and the counters.
class Engine {
 public:
  static Engine& instance() {
    static Engine engine;
    return engine;
  }

  // The program's code, compiled now or found in the cache; null when the
  // compile did not finish within `deadline` (it goes on in the background).
  std::shared_ptr<CompiledCode> get(const std::shared_ptr<const dsl::CheckedProgram>& program, CompileTier tier,
                                    std::chrono::milliseconds deadline);

  // Waits for the compiles still running in the background: they use the engine.
  ~Engine() {
    std::unique_lock lock(mutex_);
    compilesDone_.wait(lock, [&] { return running_ == 0; });
  }

  void countInterpreted() {
    std::lock_guard lock(mutex_);
    ++stats_.interpreted;
  }

  JitCacheStats stats() {
    std::lock_guard lock(mutex_);
    return stats_;
  }
  void release(llvm::orc::JITDylib& dylib);

  std::string optimisedIrText(const dsl::CheckedProgram& program) {
    const CompileTier tier = planCompile(program.program).tier;
    std::string text = codeGenerator_->optimisedIr(program, tier);
    if (tier == CompileTier::Interpreted)
      text = "; too large to compile within the time limit: this program runs in the interpreter\n" + text;
    return text;
  }

  // The sandbox test's entry (jit::linkInSandbox).
  std::string linkRaw(const std::string& irText, const std::string& function) {
    auto context = std::make_unique<llvm::LLVMContext>();
    llvm::SMDiagnostic parseError;
    auto module = llvm::parseIR(llvm::MemoryBufferRef(irText, "sandbox-test"), parseError, *context);
    if (!module) return "IR does not parse: " + parseError.getMessage().str();
    module->setDataLayout(jit_->getDataLayout());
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
  // Loads (from the persistent cache) or lowers, optimises and generates, and
  // links one program, on the calling thread, without a lock.
  std::shared_ptr<CompiledCode> compile(const std::shared_ptr<const dsl::CheckedProgram>& program, CompileTier tier);
  // Null when an object from the persistent cache does not link; throws for a fresh one.
  std::shared_ptr<CompiledCode> link(const dsl::CheckedProgram& program, std::unique_ptr<llvm::MemoryBuffer> object,
                                     bool fromDisk);
  // Everything the object code depends on (ObjectCache.h).
  std::string cacheKey(const dsl::CheckedProgram& program, CompileTier tier) const;
  void compileInBackground(std::shared_ptr<const dsl::CheckedProgram> program, CompileTier tier,
                           std::shared_ptr<PendingCompile> pending);

  Engine() {
    llvm::InitializeNativeTarget();
    llvm::InitializeNativeTargetAsmPrinter();
    auto machineBuilder = orThrow(llvm::orc::JITTargetMachineBuilder::detectHost(), "JIT: host detection");
    codeGenerator_ = std::make_unique<CodeGenerator>(machineBuilder);
    jit_ = orThrow(llvm::orc::LLJITBuilder().setJITTargetMachineBuilder(machineBuilder).create(), "JIT: LLJIT");
    if (auto error = jit_->getMainJITDylib().define(llvm::orc::absoluteSymbols(runtimeSymbols(*jit_))))
      throw std::runtime_error("JIT: runtime symbols: " + describe(std::move(error)));
    // Link errors (a missing symbol, say) are reported to the session, not
    // returned; keep them for the message of the failing call.
    jit_->getExecutionSession().setErrorReporter([this](llvm::Error error) {
      std::lock_guard lock(errorsMutex_);
      sessionErrors_ += describe(std::move(error)) + "; ";
    });
  }

  // The session errors since the last call.
  std::string takeSessionErrors() {
    std::lock_guard lock(errorsMutex_);
    return std::exchange(sessionErrors_, {});
  }

  std::unique_ptr<CodeGenerator> codeGenerator_;
  std::unique_ptr<llvm::orc::LLJIT> jit_;
  std::mutex errorsMutex_;
  std::string sessionErrors_;
  std::mutex mutex_;  // the maps and counters below
  std::unordered_map<std::string, std::weak_ptr<CompiledCode>> cache_;
  std::unordered_map<std::string, std::shared_ptr<PendingCompile>> pending_;  // by canonical source
  int running_ = 0;                                                           // compile threads
  std::condition_variable compilesDone_;
  std::atomic<long long> counter_{0};
  JitCacheStats stats_;
};

// Machine code for one program, in a JITDylib of its own; its memory goes back
// to LLVM when the last heuristic using it is dropped.
class CompiledCode {
 public:
  CompiledCode(llvm::orc::JITDylib& dylib, dsl::NativeEntry entry) : dylib_(dylib), entry_(entry) {}
  ~CompiledCode() { Engine::instance().release(dylib_); }
  dsl::NativeEntry entry() const { return entry_; }

 private:
  llvm::orc::JITDylib& dylib_;
  dsl::NativeEntry entry_;
};

std::shared_ptr<CompiledCode> Engine::get(const std::shared_ptr<const dsl::CheckedProgram>& program, CompileTier tier,
                                          std::chrono::milliseconds deadline) {
  std::shared_ptr<PendingCompile> pending;
  {
    std::lock_guard lock(mutex_);
    // Forget entries whose code is gone, so that the cache does not grow with
    // every heuristic an evolution run ever compiled.
    if (cache_.size() > 64)
      for (auto it = cache_.begin(); it != cache_.end();) it = it->second.expired() ? cache_.erase(it) : std::next(it);
    if (auto cached = cache_[program->canonical].lock()) {
      ++stats_.hits;
      return cached;
    }
    // A compile on its own thread, so that the caller can stop waiting for it.
    auto& slot = pending_[program->canonical];
    if (!slot) {
      slot = std::make_shared<PendingCompile>();
      ++running_;
      std::thread(&Engine::compileInBackground, this, program, tier, slot).detach();
    }
    pending = slot;
  }
  std::unique_lock wait(pending->mutex);
  if (!pending->finished.wait_for(wait, deadline, [&] { return pending->done; })) {
    std::lock_guard lock(mutex_);
    ++stats_.deadlineMisses;
    return nullptr;
  }
  if (pending->error) std::rethrow_exception(pending->error);
  // Moved out, so that the code's lifetime is its users' alone; a second
  // waiter for the same program finds it in the cache, or compiles it again.
  if (auto code = std::move(pending->code)) return code;
  wait.unlock();
  return get(program, tier, deadline);
}

void Engine::compileInBackground(std::shared_ptr<const dsl::CheckedProgram> program, CompileTier tier,
                                 std::shared_ptr<PendingCompile> pending) {
  std::shared_ptr<CompiledCode> code;
  std::exception_ptr error;
  try {
    code = compile(program, tier);
  } catch (...) {
    error = std::current_exception();
  }
  {
    std::lock_guard lock(mutex_);
    if (code) cache_[program->canonical] = code;
    pending_.erase(program->canonical);
  }
  {
    std::lock_guard lock(pending->mutex);
    pending->code = std::move(code);
    pending->error = error;
    pending->done = true;
  }
  pending->finished.notify_all();
  pending.reset();  // outside mutex_: dropping the last reference to late code releases it under mutex_
  std::lock_guard lock(mutex_);
  --running_;
  compilesDone_.notify_all();
}

std::string Engine::cacheKey(const dsl::CheckedProgram& program, CompileTier tier) const {
  return std::string("ails jit cache 1\ngenerator ") + generatorHash() + "\ntarget " +
         codeGenerator_->targetDescription() + "\ntier " + tierName(tier) + "\npasses " + optimisedPasses() +
         "\nsource\n" + program.canonical;
}

std::shared_ptr<CompiledCode> Engine::compile(const std::shared_ptr<const dsl::CheckedProgram>& program,
                                              CompileTier tier) {
  const std::string key = cacheKey(*program, tier);
  if (auto cached = ObjectCache::load(key)) {
    // An object that does not link (it cannot, short of a hash collision) is compiled afresh.
    if (auto code = link(*program, std::move(cached), /*fromDisk=*/true)) return code;
  }
  auto object = codeGenerator_->objectFile(*program, tier);
  if (ObjectCache::store(key, std::string_view(object->getBufferStart(), object->getBufferSize()))) {
    std::lock_guard lock(mutex_);
    ++stats_.diskStores;
  }
  return link(*program, std::move(object), /*fromDisk=*/false);
}

std::shared_ptr<CompiledCode> Engine::link(const dsl::CheckedProgram& program,
                                           std::unique_ptr<llvm::MemoryBuffer> object, bool fromDisk) {
  // A JITDylib per program: every object defines the same entry symbol.
  auto created = jit_->createJITDylib("heuristic." + std::to_string(counter_++));
  if (!created) throw std::runtime_error("JIT: creating a JITDylib: " + describe(created.takeError()));
  llvm::orc::JITDylib& dylib = *created;
  dylib.addToLinkOrder(jit_->getMainJITDylib());  // the runtime symbols, nothing else
  std::string problem;
  if (auto error = jit_->addObjectFile(dylib, std::move(object))) {
    problem = "adding object: " + describe(std::move(error));
  } else if (auto address = jit_->lookup(dylib, kEntrySymbol); !address) {
    problem = "linking " + program.program.name + ": " + takeSessionErrors() + describe(address.takeError());
  } else {
    auto code = std::make_shared<CompiledCode>(dylib, address->toPtr<dsl::NativeEntry>());
    std::lock_guard lock(mutex_);
    ++(fromDisk ? stats_.diskHits : stats_.compilations);
    ++stats_.live;
    return code;
  }
  if (auto error = jit_->getExecutionSession().removeJITDylib(dylib)) llvm::consumeError(std::move(error));
  if (fromDisk) return nullptr;
  throw std::runtime_error("JIT: " + problem);
}

void Engine::release(llvm::orc::JITDylib& dylib) {
  if (auto error = jit_->getExecutionSession().removeJITDylib(dylib)) llvm::consumeError(std::move(error));
  std::lock_guard lock(mutex_);
  --stats_.live;
}

class JitHeuristic : public dsl::Executable {
 public:
  JitHeuristic(std::shared_ptr<const dsl::CheckedProgram> program, std::shared_ptr<CompiledCode> code)
      : program_(std::move(program)), code_(std::move(code)), entry_(code_->entry()) {}
  // The generic path: the per-call values from the context (DslRuin passes them directly).
  void run(dsl::RhContext& ctx) override {
    const solver::SolutionView view{ctx.host->instance,
                                    nullptr,
                                    ctx.pred,
                                    ctx.succ,
                                    ctx.routeOf,
                                    ctx.routeLoad,
                                    ctx.routeSize,
                                    ctx.routeFirst,
                                    static_cast<int>(ctx.numRoutes),
                                    static_cast<int>(ctx.numCustomers),
                                    ctx.position};
    ctx.fuelBudget = ctx.fuel;
    const dsl::RhResult result = entry_(&ctx, &view, ctx.omega, ctx.host->random, ctx.selection);
    ctx.count = result.count;
    ctx.status = static_cast<std::int32_t>(result.status);
  }
  dsl::NativeEntry nativeEntry() const override { return entry_; }

 private:
  std::shared_ptr<const dsl::CheckedProgram> program_;
  std::shared_ptr<CompiledCode> code_;
  dsl::NativeEntry entry_;
};

}  // namespace

std::unique_ptr<dsl::Executable> compileWithJit(std::shared_ptr<const dsl::CheckedProgram> program,
                                                std::chrono::milliseconds deadline) {
  const CompileTier tier = planCompile(program->program).tier;
  if (tier == CompileTier::Interpreted) {
    Engine::instance().countInterpreted();
    return dsl::makeInterpreter(std::move(program));
  }
  auto code = Engine::instance().get(program, tier, deadline);
  if (!code) return dsl::makeInterpreter(std::move(program));
  return std::make_unique<JitHeuristic>(std::move(program), std::move(code));
}

std::string optimisedIr(const dsl::CheckedProgram& program) { return Engine::instance().optimisedIrText(program); }

std::string linkInSandbox(const std::string& irText, const std::string& function) {
  return Engine::instance().linkRaw(irText, function);
}

JitCacheStats jitCacheStats() { return Engine::instance().stats(); }

std::string optimisedPipeline() { return optimisedPasses(); }

}  // namespace ails::jit

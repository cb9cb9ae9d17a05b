#include "jit/Lowering.h"

#include "dsl/Builtins.h"
#include "dsl/FuelCost.h"
#include "dsl/Runtime.h"
#include "solver/RuinHeuristic.h"

#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Intrinsics.h>
#include <llvm/IR/Verifier.h>

#include <cstddef>
#include <map>
#include <stdexcept>
#include <type_traits>

namespace ails::jit {
namespace {

using dsl::BuiltinId;
using dsl::Expr;
using dsl::RhContext;
using dsl::RuntimeStatus;
using dsl::Stmt;
using dsl::TokenKind;
using dsl::Type;

static_assert(std::is_standard_layout_v<RhContext>, "generated code reads RhContext through offsetof");
static_assert(std::is_standard_layout_v<solver::SolutionView>, "generated code reads SolutionView through offsetof");
// The entry's random argument is the stream's state words themselves.
static_assert(std::is_standard_layout_v<solver::Random> && sizeof(solver::Random) == 4 * sizeof(std::uint64_t),
              "JIT code draws from solver::Random's four state words");

class Lowering {
 public:
  Lowering(const dsl::CheckedProgram& program, llvm::LLVMContext& context, const std::string& functionName,
           LoweringStyle style)
      : program_(program.program),
        context_(context),
        style_(style),
        module_(std::make_unique<llvm::Module>(functionName, context)),
        b_(context) {
    i1_ = b_.getInt1Ty();
    i8_ = b_.getInt8Ty();
    i32_ = b_.getInt32Ty();
    i64_ = b_.getInt64Ty();
    f64_ = b_.getDoubleTy();
    ptr_ = b_.getPtrTy();
    // dsl::NativeEntry: {count, status} (ctx, view, omega, random, selection).
    result_ = llvm::StructType::get(context, {i64_, i64_});
    auto* type = llvm::FunctionType::get(result_, {ptr_, ptr_, i64_, ptr_, ptr_}, false);
    function_ = llvm::Function::Create(type, llvm::Function::ExternalLinkage, functionName, *module_);
    function_->addFnAttr(llvm::Attribute::NoUnwind);
    function_->addParamAttr(0, llvm::Attribute::NoAlias);
    function_->addParamAttr(1, llvm::Attribute::NoAlias);
    function_->addParamAttr(1, llvm::Attribute::ReadOnly);
    ctx_ = function_->getArg(0);
    view_ = function_->getArg(1);
    omega_ = function_->getArg(2);
    randomState_ = function_->getArg(3);
    selection_ = function_->getArg(4);
  }

  std::unique_ptr<llvm::Module> run() {
    entry_ = llvm::BasicBlock::Create(context_, "entry", function_);
    exit_ = llvm::BasicBlock::Create(context_, "exit", function_);
    b_.SetInsertPoint(entry_);
    loadContext();
    for (std::size_t s = 0; s < program_.slotTypes.size(); ++s)
      slots_.push_back(b_.CreateAlloca(storageType(program_.slotTypes[s]), nullptr, llvm::Twine("v") + llvm::Twine(s)));
    fuel_ = b_.CreateAlloca(i64_, nullptr, "fuel");
    b_.CreateStore(field(i64_, offsetof(RhContext, fuelBudget)), fuel_);
    // The count lives in a register; ctx->count is written where the runtime
    // reads it (select_best). It and the status are returned.
    count_ = b_.CreateAlloca(i64_, nullptr, "count");
    b_.CreateStore(b_.getInt64(0), count_);
    status_ = b_.CreateAlloca(i64_, nullptr, "status");
    b_.CreateStore(b_.getInt64(0), status_);
    // Inline draws keep the stream's state in locals, which O2 promotes to
    // registers: in memory, every store the program makes might alias it, and
    // the optimiser's time grows with the square of the draws.
    if (style_ == LoweringStyle::Inline)
      for (int w = 0; w < 4; ++w) randomWords_[w] = b_.CreateAlloca(i64_, nullptr, "random");
    loadRandomState();
    b_.CreateStore(omega_, slots_[0]);
    for (std::size_t p = 0; p < program_.params.size(); ++p) {
      llvm::Type* type = program_.params[p].type == Type::Int ? i64_ : f64_;  // 8-byte ParamValue slots
      b_.CreateStore(b_.CreateLoad(type, b_.CreateConstGEP1_64(type, params_, p)), slots_[program_.params[p].slot]);
    }
    block(program_.body);
    if (!b_.GetInsertBlock()->getTerminator()) b_.CreateBr(exit_);

    b_.SetInsertPoint(exit_);
    // The stream first: with no store in between, EarlyCSE drops a write-back of words never drawn.
    storeRandomState();
    b_.CreateStore(b_.CreateLoad(i64_, fuel_), fieldAddress(offsetof(RhContext, fuel)));
    llvm::Value* result = b_.CreateInsertValue(llvm::UndefValue::get(result_), b_.CreateLoad(i64_, count_), 0);
    b_.CreateRet(b_.CreateInsertValue(result, b_.CreateLoad(i64_, status_), 1));
    setUpWhatTheRuntimeReads();
    // No runtime function reaches the stream or the buffer through the
    // context: the code is their only user, and loads and stores of them can
    // be folded (in a program that draws nothing, the state is not written back).
    if (!runtimeReads_.random) function_->addParamAttr(3, llvm::Attribute::NoAlias);
    if (!runtimeReads_.selection) function_->addParamAttr(4, llvm::Attribute::NoAlias);

    std::string problems;
    llvm::raw_string_ostream out(problems);
    if (llvm::verifyModule(*module_, &out)) throw std::logic_error("JIT lowering produced invalid IR: " + problems);
    return std::move(module_);
  }

 private:
  // ---- the context ----
  llvm::Value* fieldAddress(std::size_t offset) { return b_.CreateConstGEP1_64(i8_, ctx_, offset); }
  llvm::Value* field(llvm::Type* type, std::size_t offset) { return b_.CreateLoad(type, fieldAddress(offset)); }

  llvm::Value* viewField(llvm::Type* type, std::size_t offset) {
    return b_.CreateLoad(type, b_.CreateConstGEP1_64(i8_, view_, offset));
  }

  // The fields generated code never writes are read once, in the entry block:
  // the solution's from the view, the instance's from the context.
  void loadContext() {
    using solver::SolutionView;
    dist_ = field(ptr_, offsetof(RhContext, dist));
    neighbours_ = field(ptr_, offsetof(RhContext, neighbours));
    succ_ = viewField(ptr_, offsetof(SolutionView, succ));
    pred_ = viewField(ptr_, offsetof(SolutionView, pred));
    routeOf_ = viewField(ptr_, offsetof(SolutionView, routeOf));
    routeLoad_ = viewField(ptr_, offsetof(SolutionView, routeLoad));
    routeSize_ = viewField(ptr_, offsetof(SolutionView, routeSize));
    routeFirst_ = viewField(ptr_, offsetof(SolutionView, routeFirst));
    position_ = viewField(ptr_, offsetof(SolutionView, position));
    demand_ = field(ptr_, offsetof(RhContext, demand));
    xs_ = field(ptr_, offsetof(RhContext, xs));
    ys_ = field(ptr_, offsetof(RhContext, ys));
    numNodes_ = field(i64_, offsetof(RhContext, numNodes));
    numCustomers_ = field(i64_, offsetof(RhContext, numCustomers));
    numRoutes_ = b_.CreateSExt(viewField(i32_, offsetof(SolutionView, numRoutes)), i64_);
    k_ = field(i64_, offsetof(RhContext, k));
    capacity_ = field(f64_, offsetof(RhContext, capacity));
    params_ = field(ptr_, offsetof(RhContext, params));
    stamps_ = field(ptr_, offsetof(RhContext, selectedStamp));
    stamp_ = field(i32_, offsetof(RhContext, stamp));
    for (int a = 0; a < program_.numArrays; ++a)
      arrays_.push_back(field(ptr_, offsetof(RhContext, arrays) + a * sizeof(void*)));
  }

  llvm::Type* storageType(Type t) {
    switch (t) {
      case Type::Float: return f64_;
      case Type::Bool: return i1_;
      default: return i64_;
    }
  }

  // ---- control flow helpers ----
  llvm::BasicBlock* newBlock(const char* name) { return llvm::BasicBlock::Create(context_, name, function_); }

  // Branches to the fault exit recording (status, site) when `failing` holds;
  // running out of fuel also leaves the fuel at 0, as the interpreter does.
  // All checks share one fault block, which takes status and site through
  // phis: a block per check would cost code generation time for code that
  // runs at most once per call.
  void check(llvm::Value* failing, RuntimeStatus status, int site) {
    if (!faultBlock_) createFaultBlock();
    llvm::BasicBlock* ok = newBlock("ok");
    b_.CreateCondBr(failing, faultBlock_, ok);
    faultStatus_->addIncoming(b_.getInt32(static_cast<std::int32_t>(status)), b_.GetInsertBlock());
    faultSite_->addIncoming(b_.getInt32(site), b_.GetInsertBlock());
    b_.SetInsertPoint(ok);
  }

  void createFaultBlock() {
    llvm::IRBuilderBase::InsertPointGuard keep(b_);
    faultBlock_ = newBlock("fault");
    b_.SetInsertPoint(faultBlock_);
    faultStatus_ = b_.CreatePHI(i32_, 4, "fault.status");
    faultSite_ = b_.CreatePHI(i32_, 4, "fault.site");
    llvm::Value* outOfFuel =
        b_.CreateICmpEQ(faultStatus_, b_.getInt32(static_cast<std::int32_t>(RuntimeStatus::FuelExhausted)));
    b_.CreateStore(b_.CreateSelect(outOfFuel, b_.getInt64(0), b_.CreateLoad(i64_, fuel_)), fuel_);
    b_.CreateStore(faultStatus_, fieldAddress(offsetof(RhContext, status)));
    b_.CreateStore(faultSite_, fieldAddress(offsetof(RhContext, site)));
    b_.CreateStore(b_.CreateSExt(faultStatus_, i64_), status_);
    b_.CreateBr(exit_);
  }

  // After a runtime call that may fault: leave if it did (it set status and site).
  void leaveIfFaulted() {
    runtimeReads_.status = true;
    llvm::Value* status = field(i32_, offsetof(RhContext, status));
    llvm::BasicBlock* ok = newBlock("ok");
    llvm::BasicBlock* bad = newBlock("fault");
    b_.CreateCondBr(b_.CreateICmpNE(status, b_.getInt32(0)), bad, ok);
    b_.SetInsertPoint(bad);
    b_.CreateStore(b_.CreateSExt(status, i64_), status_);
    b_.CreateBr(exit_);
    b_.SetInsertPoint(ok);
  }

  // The context fields runtime functions read that change per call, set at
  // entry only in programs that call such functions: a call of any other
  // program stores nothing but the stamp. A runtime call that needs one of
  // them sets its flag.
  struct RuntimeReads {
    bool status = false;     // ctx->status is 0 until a runtime call faults (leaveIfFaulted)
    bool random = false;     // ctx->host->random is the entry's stream (runtime draws)
    bool selection = false;  // ctx->selection is the entry's buffer (select_best)
    bool pool = false;       // the candidate pool starts empty (offer, select_best)
    bool solution = false;   // ctx's numRoutes, routeOf, routeSize are the view's (route arrays, centroids)
  };
  void setUpWhatTheRuntimeReads() {
    b_.SetInsertPoint(entry_, entry_->getFirstInsertionPt());
    if (runtimeReads_.status) b_.CreateStore(b_.getInt32(0), fieldAddress(offsetof(RhContext, status)));
    if (runtimeReads_.random) {
      llvm::Value* host = field(ptr_, offsetof(RhContext, host));
      b_.CreateStore(randomState_, b_.CreateConstGEP1_64(i8_, host, offsetof(dsl::RhHost, random)));
    }
    if (runtimeReads_.selection) b_.CreateStore(selection_, fieldAddress(offsetof(RhContext, selection)));
    if (runtimeReads_.pool) {
      b_.CreateStore(b_.getInt64(0), fieldAddress(offsetof(RhContext, poolSize)));
      b_.CreateStore(b_.getInt64(0), fieldAddress(offsetof(RhContext, offersMade)));
    }
    if (runtimeReads_.solution) {
      using solver::SolutionView;
      b_.CreateStore(b_.CreateSExt(viewField(i32_, offsetof(SolutionView, numRoutes)), i64_),
                     fieldAddress(offsetof(RhContext, numRoutes)));
      b_.CreateStore(viewField(ptr_, offsetof(SolutionView, routeOf)), fieldAddress(offsetof(RhContext, routeOf)));
      b_.CreateStore(viewField(ptr_, offsetof(SolutionView, routeSize)), fieldAddress(offsetof(RhContext, routeSize)));
    }
  }

  // The back-edge charge of `loop`: the cost of one iteration (dsl/FuelCost.h).
  void burn(const Stmt& loop) {
    llvm::Value* left = b_.CreateSub(b_.CreateLoad(i64_, fuel_), b_.getInt64(loop.fuelCost));
    check(b_.CreateICmpSLT(left, b_.getInt64(0)), RuntimeStatus::FuelExhausted, loop.site);
    b_.CreateStore(left, fuel_);
  }

  bool terminated() const { return b_.GetInsertBlock()->getTerminator() != nullptr; }
  // Code after break/continue/return is unreachable; it still gets a block.
  void continueInDeadBlock() { b_.SetInsertPoint(newBlock("dead")); }

  llvm::FunctionCallee runtime(const char* name, llvm::Type* result, std::vector<llvm::Type*> params) {
    return module_->getOrInsertFunction(name, llvm::FunctionType::get(result, params, false));
  }

  // ---- statements ----
  void block(const dsl::Block& statements) {
    for (const auto& s : statements) {
      if (terminated()) continueInDeadBlock();
      statement(*s);
    }
  }

  struct LoopTargets {
    llvm::BasicBlock* continueTo;
    llvm::BasicBlock* breakTo;
  };

  void statement(const Stmt& s) {
    switch (s.kind) {
      case Stmt::Kind::Let:
        if (dsl::isArray(program_.slotTypes[s.slot])) {
          llvm::Value* init = expr(*s.value->args[0]);
          llvm::Value* bits = toBits(init, s.value->args[0]->type);
          const bool routes = dsl::isRouteArray(program_.slotTypes[s.slot]);
          runtimeReads_.solution |= routes;
          b_.CreateCall(runtime(routes ? "ails_rh_fill_routes" : "ails_rh_fill", b_.getVoidTy(), {ptr_, i32_, i64_}),
                        {ctx_, b_.getInt32(program_.arrayIndexOfSlot[s.slot]), bits});
          return;
        }
        b_.CreateStore(expr(*s.value), slots_[s.slot]);
        return;
      case Stmt::Kind::Assign: {
        llvm::Value* v = expr(*s.value);
        const Type type = program_.slotTypes[s.slot];
        if (s.op != TokenKind::Assign) v = compound(s.op, type, b_.CreateLoad(storageType(type), slots_[s.slot]), v);
        b_.CreateStore(v, slots_[s.slot]);
        return;
      }
      case Stmt::Kind::IndexAssign: {
        llvm::Value* index = expr(*s.index);
        llvm::Value* v = expr(*s.value);
        check(b_.CreateICmpUGE(index, indexBound(program_.slotTypes[s.slot])), RuntimeStatus::IndexOutOfRange, s.site);
        llvm::Value* cell = b_.CreateGEP(i64_, array(s.slot), index);
        const Type element = dsl::elementType(program_.slotTypes[s.slot]);
        if (s.op != TokenKind::Assign) v = compound(s.op, element, fromBits(b_.CreateLoad(i64_, cell), element), v);
        b_.CreateStore(toBits(v, element), cell);
        return;
      }
      case Stmt::Kind::Call: expr(*s.value); return;
      case Stmt::Kind::If: {
        llvm::Value* c = expr(*s.value);
        llvm::BasicBlock* thenBlock = newBlock("then");
        llvm::BasicBlock* elseBlock = newBlock("else");
        llvm::BasicBlock* join = newBlock("endif");
        b_.CreateCondBr(c, thenBlock, elseBlock);
        b_.SetInsertPoint(thenBlock);
        block(s.body);
        if (!terminated()) b_.CreateBr(join);
        b_.SetInsertPoint(elseBlock);
        block(s.elseBody);
        if (!terminated()) b_.CreateBr(join);
        b_.SetInsertPoint(join);
        return;
      }
      case Stmt::Kind::While: {
        llvm::BasicBlock* header = newBlock("while.cond");
        llvm::BasicBlock* body = newBlock("while.body");
        llvm::BasicBlock* latch = newBlock("while.latch");
        llvm::BasicBlock* done = newBlock("while.end");
        b_.CreateBr(header);
        b_.SetInsertPoint(header);
        b_.CreateCondBr(expr(*s.value), body, done);
        b_.SetInsertPoint(body);
        loopBody(s.body, latch, done);
        burn(s);
        b_.CreateBr(header);
        b_.SetInsertPoint(done);
        return;
      }
      case Stmt::Kind::For: forLoop(s); return;
      case Stmt::Kind::Break: b_.CreateBr(loops_.back().breakTo); return;
      case Stmt::Kind::Continue: b_.CreateBr(loops_.back().continueTo); return;
      case Stmt::Kind::Return:
        if (returns_.empty()) {
          b_.CreateBr(exit_);
          return;
        }
        if (s.value) b_.CreateStore(expr(*s.value), slots_[s.slot]);
        b_.CreateBr(returns_.back());
        return;
    }
  }

  // A helper's body in place of its call (no helper runs twice at once, so
  // its parameters and locals are the program's slots); `return` jumps to the
  // end of this copy. Every argument is evaluated before any is bound: one
  // may call the same helper.
  llvm::Value* helperCall(const Expr& e) {
    const dsl::Helper& h = program_.helpers[e.helper];
    std::vector<llvm::Value*> values(h.params.size(), nullptr);
    for (std::size_t i = 0; i < h.params.size(); ++i)
      if (dsl::isArray(h.params[i].type))
        boundArrays_[h.params[i].slot] = arrayIndex(e.args[i]->slot);
      else
        values[i] = expr(*e.args[i]);
    for (std::size_t i = 0; i < h.params.size(); ++i)
      if (values[i]) b_.CreateStore(values[i], slots_[h.params[i].slot]);
    llvm::BasicBlock* done = newBlock("fn.return");
    returns_.push_back(done);
    std::vector<LoopTargets> callerLoops = std::move(loops_);
    loops_.clear();
    block(h.body);
    loops_ = std::move(callerLoops);
    returns_.pop_back();
    if (!terminated()) b_.CreateBr(done);
    b_.SetInsertPoint(done);
    return h.resultSlot >= 0 ? b_.CreateLoad(storageType(h.result), slots_[h.resultSlot]) : nullptr;
  }

  // A declared array's index, or that of the one a helper's array parameter names at this call.
  int arrayIndex(int slot) const {
    const int declared = program_.arrayIndexOfSlot[slot];
    return declared >= 0 ? declared : boundArrays_.at(slot);
  }
  llvm::Value* array(int slot) { return arrays_[arrayIndex(slot)]; }

  // A loop's body: `continue` goes to `latch`, `break` to `breakTo`; leaves
  // the builder at the latch.
  void loopBody(const dsl::Block& body, llvm::BasicBlock* latch, llvm::BasicBlock* breakTo) {
    loops_.push_back({latch, breakTo});
    block(body);
    loops_.pop_back();
    if (!terminated()) b_.CreateBr(latch);
    b_.SetInsertPoint(latch);
  }

  // One loop shape for every source: a counter (index or node) that starts at
  // `first`, runs while `more(counter)`, gives the loop variable through
  // `element(counter)` and steps with `step(counter)`.
  //
  // `last`, when given, is the counter's bound (the loop runs first..last-1 at
  // most) and lets an innermost loop charge its fuel without a test per
  // iteration: with F fuel on entry and a charge of w per iteration it runs at
  // most min(last - first, F / w + 1) times, charging unconditionally, and
  // faults after the loop if that cut it short. That is exactly the
  // interpreter's behaviour (the fault comes at the back edge of iteration
  // F / w + 1) because the body, having no loop of its own, no built-in that
  // charges its work and no call of a helper with either, cannot spend fuel.
  template <class More, class Element, class Step>
  void countedLoop(const Stmt& s, llvm::Value* first, More more, Element element, Step step,
                   llvm::Value* last = nullptr) {
    const bool bulkFuel = last && !dsl::spendsFuel(s.body, program_.helpers);
    llvm::Value* limit = nullptr;
    if (bulkFuel) {
      // In unsigned arithmetic, so that no range bound can overflow:
      // trips = last - first (or 0), runs = min(trips, fuel / w + 1), limit = first + runs <= last.
      llvm::Value* trips = b_.CreateSelect(b_.CreateICmpSGT(last, first), b_.CreateSub(last, first), b_.getInt64(0));
      llvm::Value* budget =
          b_.CreateAdd(b_.CreateUDiv(b_.CreateLoad(i64_, fuel_), b_.getInt64(s.fuelCost)), b_.getInt64(1));
      llvm::Value* runs = b_.CreateSelect(b_.CreateICmpULT(budget, trips), budget, trips);
      limit = b_.CreateAdd(first, runs);
    }
    llvm::BasicBlock* before = b_.GetInsertBlock();
    llvm::BasicBlock* header = newBlock("for.cond");
    llvm::BasicBlock* body = newBlock("for.body");
    llvm::BasicBlock* latch = newBlock("for.latch");
    llvm::BasicBlock* done = newBlock("for.end");
    b_.CreateBr(header);
    b_.SetInsertPoint(header);
    llvm::PHINode* counter = b_.CreatePHI(i64_, 2, "counter");
    counter->addIncoming(first, before);
    b_.CreateCondBr(bulkFuel ? b_.CreateICmpNE(counter, limit) : more(counter), body, done);
    b_.SetInsertPoint(body);
    b_.CreateStore(element(counter), slots_[s.slot]);
    llvm::BasicBlock* exitByBreak = newBlock("for.break");
    loopBody(s.body, latch, exitByBreak);
    if (bulkFuel)
      b_.CreateStore(b_.CreateSub(b_.CreateLoad(i64_, fuel_), b_.getInt64(s.fuelCost)), fuel_);
    else
      burn(s);
    llvm::Value* next = step(counter);
    counter->addIncoming(next, b_.GetInsertBlock());
    b_.CreateBr(header);
    b_.SetInsertPoint(done);
    // Ended by the fuel limit rather than the bound: the budget is gone.
    if (bulkFuel)
      check(b_.CreateICmpSLT(b_.CreateLoad(i64_, fuel_), b_.getInt64(0)), RuntimeStatus::FuelExhausted, s.site);
    b_.CreateBr(exitByBreak);
    b_.SetInsertPoint(exitByBreak);
  }

  void forLoop(const Stmt& s) {
    const auto plusOne = [&](llvm::Value* i) { return b_.CreateAdd(i, b_.getInt64(1)); };
    const auto itself = [](llvm::Value* i) { return i; };
    switch (s.loopSource) {
      case dsl::LoopSource::Neighbours: {
        llvm::Value* row = b_.CreateGEP(i32_, neighbours_, b_.CreateMul(expr(*s.loopArgs[0]), k_));
        countedLoop(
            s, b_.getInt64(0), [&](llvm::Value* i) { return b_.CreateICmpSLT(i, k_); },
            [&](llvm::Value* i) { return b_.CreateSExt(b_.CreateLoad(i32_, b_.CreateGEP(i32_, row, i)), i64_); },
            plusOne, k_);
        return;
      }
      case dsl::LoopSource::Customers:
        countedLoop(
            s, b_.getInt64(1), [&](llvm::Value* c) { return b_.CreateICmpSLE(c, numCustomers_); }, itself, plusOne,
            b_.CreateAdd(numCustomers_, b_.getInt64(1)));
        return;
      case dsl::LoopSource::RouteCustomers: {
        llvm::Value* first = load32(routeFirst_, expr(*s.loopArgs[0]));
        countedLoop(
            s, first, [&](llvm::Value* c) { return b_.CreateICmpNE(c, b_.getInt64(0)); }, itself,
            [&](llvm::Value* c) { return load32(succ_, c); });
        return;
      }
      case dsl::LoopSource::Range: {
        llvm::Value* lo = expr(*s.loopArgs[0]);
        llvm::Value* hi = expr(*s.loopArgs[1]);
        countedLoop(
            s, lo, [&](llvm::Value* i) { return b_.CreateICmpSLT(i, hi); }, itself, plusOne, hi);
        return;
      }
    }
  }

  // ---- values ----
  llvm::Value* indexBound(Type array) { return dsl::isRouteArray(array) ? numRoutes_ : numNodes_; }

  llvm::Value* load32(llvm::Value* base, llvm::Value* index) {
    return b_.CreateSExt(b_.CreateLoad(i32_, b_.CreateGEP(i32_, base, index)), i64_);
  }

  llvm::Value* toBits(llvm::Value* v, Type t) {
    if (t == Type::Float) return b_.CreateBitCast(v, i64_);
    if (t == Type::Bool) return b_.CreateZExt(v, i64_);
    return v;
  }
  llvm::Value* fromBits(llvm::Value* bits, Type t) {
    if (t == Type::Float) return b_.CreateBitCast(bits, f64_);
    if (t == Type::Bool) return b_.CreateICmpNE(bits, b_.getInt64(0));
    return bits;
  }

  llvm::Value* compound(TokenKind op, Type type, llvm::Value* old, llvm::Value* v) {
    const TokenKind binary = op == TokenKind::PlusAssign    ? TokenKind::Plus
                             : op == TokenKind::MinusAssign ? TokenKind::Minus
                             : op == TokenKind::StarAssign  ? TokenKind::Star
                                                            : TokenKind::Slash;
    return arithmetic(binary, type, old, v);
  }

  llvm::Value* arithmetic(TokenKind op, Type type, llvm::Value* a, llvm::Value* c) {
    if (type == Type::Float) {
      switch (op) {
        case TokenKind::Plus: return b_.CreateFAdd(a, c);
        case TokenKind::Minus: return b_.CreateFSub(a, c);
        case TokenKind::Star: return b_.CreateFMul(a, c);
        default: return b_.CreateFDiv(a, c);
      }
    }
    switch (op) {
      case TokenKind::Plus: return b_.CreateAdd(a, c);
      case TokenKind::Minus: return b_.CreateSub(a, c);
      case TokenKind::Star: return b_.CreateMul(a, c);
      default: {
        // x / 0 = 0, x % 0 = 0, x / -1 = -x (wrapping), x % -1 = 0: no trap.
        llvm::Value* zero = b_.CreateICmpEQ(c, b_.getInt64(0));
        llvm::Value* minusOne = b_.CreateICmpEQ(c, b_.getInt64(-1));
        llvm::Value* safe = b_.CreateSelect(b_.CreateOr(zero, minusOne), b_.getInt64(1), c);
        if (op == TokenKind::Percent)
          return b_.CreateSelect(b_.CreateOr(zero, minusOne), b_.getInt64(0), b_.CreateSRem(a, safe));
        llvm::Value* q = b_.CreateSelect(minusOne, b_.CreateSub(b_.getInt64(0), a), b_.CreateSDiv(a, safe));
        return b_.CreateSelect(zero, b_.getInt64(0), q);
      }
    }
  }

  llvm::Value* compare(TokenKind op, Type type, llvm::Value* a, llvm::Value* c) {
    if (type == Type::Float) {
      switch (op) {
        case TokenKind::Equal: return b_.CreateFCmpOEQ(a, c);
        case TokenKind::NotEqual: return b_.CreateFCmpUNE(a, c);
        case TokenKind::Less: return b_.CreateFCmpOLT(a, c);
        case TokenKind::LessEqual: return b_.CreateFCmpOLE(a, c);
        case TokenKind::Greater: return b_.CreateFCmpOGT(a, c);
        default: return b_.CreateFCmpOGE(a, c);
      }
    }
    switch (op) {
      case TokenKind::Equal: return b_.CreateICmpEQ(a, c);
      case TokenKind::NotEqual: return b_.CreateICmpNE(a, c);
      case TokenKind::Less: return b_.CreateICmpSLT(a, c);
      case TokenKind::LessEqual: return b_.CreateICmpSLE(a, c);
      case TokenKind::Greater: return b_.CreateICmpSGT(a, c);
      default: return b_.CreateICmpSGE(a, c);
    }
  }

  // a and b / a or b, evaluating b only when needed.
  llvm::Value* shortCircuit(const Expr& e) {
    const bool isAnd = e.kind == Expr::Kind::And;
    llvm::Value* left = expr(*e.args[0]);
    llvm::BasicBlock* leftEnd = b_.GetInsertBlock();
    llvm::BasicBlock* rightBlock = newBlock(isAnd ? "and.rhs" : "or.rhs");
    llvm::BasicBlock* join = newBlock(isAnd ? "and.end" : "or.end");
    if (isAnd)
      b_.CreateCondBr(left, rightBlock, join);
    else
      b_.CreateCondBr(left, join, rightBlock);
    b_.SetInsertPoint(rightBlock);
    llvm::Value* right = expr(*e.args[1]);
    llvm::BasicBlock* rightEnd = b_.GetInsertBlock();
    b_.CreateBr(join);
    b_.SetInsertPoint(join);
    llvm::PHINode* phi = b_.CreatePHI(i1_, 2);
    phi->addIncoming(b_.getInt1(!isAnd), leftEnd);
    phi->addIncoming(right, rightEnd);
    return phi;
  }

  llvm::Value* expr(const Expr& e) {
    switch (e.kind) {
      case Expr::Kind::IntLiteral: return b_.getInt64(e.intValue);
      case Expr::Kind::FloatLiteral: return llvm::ConstantFP::get(f64_, e.floatValue);
      case Expr::Kind::BoolLiteral: return b_.getInt1(e.boolValue);
      case Expr::Kind::Variable: return b_.CreateLoad(storageType(e.type), slots_[e.slot]);
      case Expr::Kind::ToFloat: return b_.CreateSIToFP(expr(*e.args[0]), f64_);
      case Expr::Kind::Negate: {
        llvm::Value* v = expr(*e.args[0]);
        return e.type == Type::Float ? b_.CreateFNeg(v) : b_.CreateSub(b_.getInt64(0), v);
      }
      case Expr::Kind::Not: return b_.CreateNot(expr(*e.args[0]));
      case Expr::Kind::And:
      case Expr::Kind::Or: return shortCircuit(e);
      case Expr::Kind::Binary: {
        llvm::Value* a = expr(*e.args[0]);
        llvm::Value* c = expr(*e.args[1]);
        if (e.type == Type::Bool) return compare(e.op, e.operandType, a, c);
        return arithmetic(e.op, e.operandType, a, c);
      }
      case Expr::Kind::Index: {
        llvm::Value* index = expr(*e.args[1]);
        check(b_.CreateICmpUGE(index, indexBound(e.args[0]->type)), RuntimeStatus::IndexOutOfRange, e.site);
        llvm::Value* cell = b_.CreateGEP(i64_, array(e.args[0]->slot), index);
        return fromBits(b_.CreateLoad(i64_, cell), e.type);
      }
      case Expr::Kind::Call: return call(e);
      case Expr::Kind::HelperCall: return helperCall(e);
    }
    return nullptr;
  }

  // A pointer that may be null (no dense matrix, no coordinates): load when
  // present, else the fallback.
  template <class Fallback>
  llvm::Value* loadOr(llvm::Value* base, llvm::Value* index, Fallback fallback) {
    llvm::BasicBlock* present = newBlock("present");
    llvm::BasicBlock* absent = newBlock("absent");
    llvm::BasicBlock* join = newBlock("loaded");
    b_.CreateCondBr(b_.CreateIsNotNull(base), present, absent);
    b_.SetInsertPoint(present);
    llvm::Value* loaded = b_.CreateLoad(f64_, b_.CreateGEP(f64_, base, index));
    b_.CreateBr(join);
    b_.SetInsertPoint(absent);
    llvm::Value* other = fallback();
    llvm::BasicBlock* absentEnd = b_.GetInsertBlock();
    b_.CreateBr(join);
    b_.SetInsertPoint(join);
    llvm::PHINode* phi = b_.CreatePHI(f64_, 2);
    phi->addIncoming(loaded, present);
    phi->addIncoming(other, absentEnd);
    return phi;
  }

  llvm::Value* selectInline(llvm::Value* c) {
    // dsl::selectCustomer: if (c == 0 || stamps[c] == stamp) false; else mark, append, true
    llvm::Value* mark = b_.CreateGEP(i32_, stamps_, c);
    llvm::Value* taken =
        b_.CreateOr(b_.CreateICmpEQ(c, b_.getInt64(0)), b_.CreateICmpEQ(b_.CreateLoad(i32_, mark), stamp_));
    llvm::BasicBlock* before = b_.GetInsertBlock();
    llvm::BasicBlock* add = newBlock("select.add");
    llvm::BasicBlock* join = newBlock("select.end");
    b_.CreateCondBr(taken, join, add);
    b_.SetInsertPoint(add);
    b_.CreateStore(stamp_, mark);
    llvm::Value* count = b_.CreateLoad(i64_, count_);
    b_.CreateStore(b_.CreateTrunc(c, i32_), b_.CreateGEP(i32_, selection_, count));
    b_.CreateStore(b_.CreateAdd(count, b_.getInt64(1)), count_);
    b_.CreateBr(join);
    b_.SetInsertPoint(join);
    llvm::PHINode* phi = b_.CreatePHI(i1_, 2);
    phi->addIncoming(b_.getInt1(false), before);
    phi->addIncoming(b_.getInt1(true), add);
    return phi;
  }

  // Between the stream's state in the context and its copy in locals (inline
  // style only): at entry, at exit, and around runtime calls that draw.
  void loadRandomState() {
    if (style_ != LoweringStyle::Inline) return;
    for (int w = 0; w < 4; ++w)
      b_.CreateStore(b_.CreateLoad(i64_, b_.CreateConstGEP1_64(i64_, randomState_, w)), randomWords_[w]);
  }
  void storeRandomState() {
    if (style_ != LoweringStyle::Inline) return;
    for (int w = 0; w < 4; ++w)
      b_.CreateStore(b_.CreateLoad(i64_, randomWords_[w]), b_.CreateConstGEP1_64(i64_, randomState_, w));
  }

  // solver::Random::next (xoshiro256**) on the stream's state in locals.
  llvm::Value* randomNext() {
    llvm::Value* words[4];
    for (int w = 0; w < 4; ++w) words[w] = b_.CreateLoad(i64_, randomWords_[w]);
    const auto rotl = [&](llvm::Value* x, int k) {
      return b_.CreateIntrinsic(llvm::Intrinsic::fshl, {i64_}, {x, x, b_.getInt64(k)});
    };
    llvm::Value* result = b_.CreateMul(rotl(b_.CreateMul(words[1], b_.getInt64(5)), 7), b_.getInt64(9));
    llvm::Value* t = b_.CreateShl(words[1], 17);
    words[2] = b_.CreateXor(words[2], words[0]);
    words[3] = b_.CreateXor(words[3], words[1]);
    words[1] = b_.CreateXor(words[1], words[2]);
    words[0] = b_.CreateXor(words[0], words[3]);
    words[2] = b_.CreateXor(words[2], t);
    words[3] = rotl(words[3], 45);
    for (int w = 0; w < 4; ++w) b_.CreateStore(words[w], randomWords_[w]);
    return result;
  }

  // Uniform in [0, bound): solver::Random::below's multiply-shift.
  llvm::Value* randomBelow(llvm::Value* bound) {
    if (style_ == LoweringStyle::Compact) {
      runtimeReads_.random = true;
      return b_.CreateCall(runtime("ails_rh_random_below", i64_, {ptr_, i64_}), {ctx_, bound});
    }
    llvm::Type* i128 = b_.getInt128Ty();
    llvm::Value* product = b_.CreateMul(b_.CreateZExt(randomNext(), i128), b_.CreateZExt(bound, i128));
    return b_.CreateTrunc(b_.CreateLShr(product, 64), i64_);
  }

  llvm::Value* mathCall(const char* name, const std::vector<llvm::Value*>& args) {
    std::vector<llvm::Type*> types(args.size(), f64_);
    return b_.CreateCall(runtime(name, f64_, types), args);
  }

  // A runtime function that charges its work (dsl/Runtime.h): the fuel, the
  // count and the random stream go to the context before it and come back
  // after; it may read the solution's routes and draw.
  llvm::Value* chargingCall(const char* name, llvm::Type* result, std::vector<llvm::Type*> params,
                            std::vector<llvm::Value*> args) {
    runtimeReads_.random = runtimeReads_.solution = true;
    b_.CreateStore(b_.CreateLoad(i64_, fuel_), fieldAddress(offsetof(RhContext, fuel)));
    b_.CreateStore(b_.CreateLoad(i64_, count_), fieldAddress(offsetof(RhContext, count)));
    storeRandomState();
    llvm::Value* v = b_.CreateCall(runtime(name, result, std::move(params)), args);
    loadRandomState();
    b_.CreateStore(field(i64_, offsetof(RhContext, fuel)), fuel_);
    leaveIfFaulted();
    return v;
  }

  llvm::Value* call(const Expr& e) {
    if (e.builtin == BuiltinId::Fill) {
      const Type arrayType = e.args[0]->type;
      llvm::Value* bits = toBits(expr(*e.args[1]), dsl::elementType(arrayType));
      chargingCall("ails_rh_fill_array", b_.getVoidTy(), {ptr_, i32_, i64_, i32_, i32_},
                   {ctx_, b_.getInt32(arrayIndex(e.args[0]->slot)), bits, b_.getInt32(dsl::isRouteArray(arrayType)),
                    b_.getInt32(e.site)});
      return nullptr;
    }
    std::vector<llvm::Value*> a;
    for (const auto& arg : e.args) a.push_back(expr(*arg));
    switch (e.builtin) {
      case BuiltinId::NumCustomers: return numCustomers_;
      case BuiltinId::NumRoutes: return numRoutes_;
      case BuiltinId::Capacity: return capacity_;
      case BuiltinId::Dist:
        return loadOr(dist_, b_.CreateAdd(b_.CreateMul(a[0], numNodes_), a[1]), [&] {
          return b_.CreateCall(runtime("ails_rh_dist_computed", f64_, {ptr_, i64_, i64_}), {ctx_, a[0], a[1]});
        });
      case BuiltinId::Demand: return b_.CreateSIToFP(load32(demand_, a[0]), f64_);
      case BuiltinId::X: return loadOr(xs_, a[0], [&] { return llvm::ConstantFP::get(f64_, 0.0); });
      case BuiltinId::Y: return loadOr(ys_, a[0], [&] { return llvm::ConstantFP::get(f64_, 0.0); });
      case BuiltinId::Depot: return b_.getInt64(0);
      case BuiltinId::IsDepot: return b_.CreateICmpEQ(a[0], b_.getInt64(0));
      case BuiltinId::RouteOf:
      case BuiltinId::Next:
      case BuiltinId::Prev:
        check(b_.CreateICmpEQ(a[0], b_.getInt64(0)), RuntimeStatus::DepotHasNoRoute, e.site);
        return load32(e.builtin == BuiltinId::RouteOf ? routeOf_ : e.builtin == BuiltinId::Next ? succ_ : pred_, a[0]);
      case BuiltinId::First: return load32(routeFirst_, a[0]);
      case BuiltinId::Position:
        check(b_.CreateICmpEQ(a[0], b_.getInt64(0)), RuntimeStatus::DepotHasNoRoute, e.site);
        return load32(position_, a[0]);
      case BuiltinId::RouteCentroidX:
      case BuiltinId::RouteCentroidY:
        return chargingCall("ails_rh_route_centroid", f64_, {ptr_, i64_, i32_, i32_},
                            {ctx_, a[0], b_.getInt32(e.builtin == BuiltinId::RouteCentroidY), b_.getInt32(e.site)});
      case BuiltinId::RandomUnselected:
        return chargingCall("ails_rh_random_unselected", i64_, {ptr_, i32_}, {ctx_, b_.getInt32(e.site)});
      case BuiltinId::RouteLoad: return b_.CreateSIToFP(load32(routeLoad_, a[0]), f64_);
      case BuiltinId::RouteSize: return load32(routeSize_, a[0]);
      case BuiltinId::AvgRouteSize:
        return b_.CreateFDiv(b_.CreateSIToFP(numCustomers_, f64_), b_.CreateSIToFP(numRoutes_, f64_));
      case BuiltinId::Neighbour:
        check(b_.CreateICmpUGE(a[1], k_), RuntimeStatus::BadNeighbourIndex, e.site);
        return load32(neighbours_, b_.CreateAdd(b_.CreateMul(a[0], k_), a[1]));
      case BuiltinId::NumNeighbours: return k_;
      case BuiltinId::RandomCustomer: return b_.CreateAdd(b_.getInt64(1), randomBelow(numCustomers_));
      case BuiltinId::RandomInt: {
        runtimeReads_.random = true;
        storeRandomState();
        llvm::Value* v = b_.CreateCall(runtime("ails_rh_random_int", i64_, {ptr_, i64_, i64_, i32_}),
                                       {ctx_, a[0], a[1], b_.getInt32(e.site)});
        loadRandomState();
        leaveIfFaulted();
        return v;
      }
      case BuiltinId::RandomFloat:
        if (style_ == LoweringStyle::Compact) {
          runtimeReads_.random = true;
          return b_.CreateCall(runtime("ails_rh_random_float", f64_, {ptr_}), {ctx_});
        }
        // solver::Random::uniform: the top 53 bits times 2^-53.
        return b_.CreateFMul(b_.CreateUIToFP(b_.CreateLShr(randomNext(), 11), f64_),
                             llvm::ConstantFP::get(f64_, 0x1.0p-53));
      case BuiltinId::RandomRoute: return randomBelow(numRoutes_);
      case BuiltinId::Select: return selectInline(a[0]);
      case BuiltinId::Selected: return b_.CreateICmpEQ(b_.CreateLoad(i32_, b_.CreateGEP(i32_, stamps_, a[0])), stamp_);
      case BuiltinId::Count: return b_.CreateLoad(i64_, count_);
      case BuiltinId::Offer:
        runtimeReads_.pool = true;
        b_.CreateCall(runtime("ails_rh_offer", b_.getVoidTy(), {ptr_, i64_, f64_, i32_}),
                      {ctx_, a[0], a[1], b_.getInt32(e.site)});
        leaveIfFaulted();
        return nullptr;
      case BuiltinId::SelectBest: {
        runtimeReads_.pool = runtimeReads_.selection = true;
        llvm::Value* countAddress = fieldAddress(offsetof(RhContext, count));
        b_.CreateStore(b_.CreateLoad(i64_, count_), countAddress);
        llvm::Value* taken = b_.CreateCall(runtime("ails_rh_select_best", i64_, {ptr_, i64_}), {ctx_, a[0]});
        b_.CreateStore(b_.CreateLoad(i64_, countAddress), count_);
        return taken;
      }
      case BuiltinId::Min:
      case BuiltinId::Max: {
        const bool isMin = e.builtin == BuiltinId::Min;
        if (e.type != Type::Float)
          return b_.CreateSelect(isMin ? b_.CreateICmpSLT(a[1], a[0]) : b_.CreateICmpSGT(a[1], a[0]), a[1], a[0]);
        // dsl::floatMin / floatMax: (b < a or a is NaN) ? b : a
        llvm::Value* better = isMin ? b_.CreateFCmpOLT(a[1], a[0]) : b_.CreateFCmpOGT(a[1], a[0]);
        return b_.CreateSelect(b_.CreateOr(better, b_.CreateFCmpUNO(a[0], a[0])), a[1], a[0]);
      }
      case BuiltinId::Abs:
        if (e.type == Type::Float) return b_.CreateUnaryIntrinsic(llvm::Intrinsic::fabs, a[0]);
        return b_.CreateSelect(b_.CreateICmpSLT(a[0], b_.getInt64(0)), b_.CreateSub(b_.getInt64(0), a[0]), a[0]);
      case BuiltinId::Sqrt: return b_.CreateUnaryIntrinsic(llvm::Intrinsic::sqrt, a[0]);
      case BuiltinId::Exp: return mathCall("ails_rh_exp", a);
      case BuiltinId::Log: return mathCall("ails_rh_log", a);
      case BuiltinId::Pow: return mathCall("ails_rh_pow", a);
      case BuiltinId::Floor: return mathCall("ails_rh_floor", a);
      case BuiltinId::Ceil: return mathCall("ails_rh_ceil", a);
      case BuiltinId::Atan2: return mathCall("ails_rh_atan2", a);
      case BuiltinId::Sin: return mathCall("ails_rh_sin", a);
      case BuiltinId::Cos: return mathCall("ails_rh_cos", a);
      case BuiltinId::Tan: return mathCall("ails_rh_tan", a);
      case BuiltinId::Pi: return llvm::ConstantFP::get(f64_, dsl::kPi);
      case BuiltinId::ToInt:
        switch (e.args[0]->type) {
          case Type::Float: return b_.CreateIntrinsic(llvm::Intrinsic::fptosi_sat, {i64_, f64_}, {a[0]});
          case Type::Bool: return b_.CreateZExt(a[0], i64_);
          default: return a[0];
        }
      case BuiltinId::ToFloat: return a[0];  // the checker made the int operand a float already
      case BuiltinId::ToCustomer:
        check(b_.CreateICmpUGT(a[0], numCustomers_), RuntimeStatus::BadCustomer, e.site);
        return a[0];
      case BuiltinId::ToRoute: check(b_.CreateICmpUGE(a[0], numRoutes_), RuntimeStatus::BadRoute, e.site); return a[0];
      case BuiltinId::Array:
      case BuiltinId::RouteArray:   // lowered by the let
      case BuiltinId::Fill: break;  // lowered above
    }
    throw std::logic_error("JIT lowering: built-in without a lowering");
  }

  const dsl::Program& program_;
  llvm::LLVMContext& context_;
  const LoweringStyle style_;
  std::unique_ptr<llvm::Module> module_;
  llvm::IRBuilder<> b_;
  llvm::Type *i1_, *i8_, *i32_, *i64_, *f64_, *ptr_;
  llvm::Function* function_;
  llvm::Value* ctx_;
  llvm::BasicBlock *entry_ = nullptr, *exit_ = nullptr;
  std::vector<llvm::AllocaInst*> slots_;
  llvm::AllocaInst* fuel_ = nullptr;
  llvm::AllocaInst* count_ = nullptr;
  llvm::AllocaInst* status_ = nullptr;
  llvm::BasicBlock* faultBlock_ = nullptr;
  llvm::PHINode *faultStatus_ = nullptr, *faultSite_ = nullptr;
  llvm::StructType* result_;
  llvm::Value* view_;
  RuntimeReads runtimeReads_;
  std::vector<LoopTargets> loops_;
  std::vector<llvm::BasicBlock*> returns_;  // where `return` goes in the helper copies being lowered
  std::map<int, int> boundArrays_;          // a helper's array parameter slot: the index of the array it names
  llvm::Value *dist_, *neighbours_, *succ_, *pred_, *routeOf_, *routeLoad_, *routeSize_, *routeFirst_, *demand_;
  llvm::Value *xs_, *ys_, *numNodes_, *numCustomers_, *numRoutes_, *k_, *capacity_, *omega_, *params_;
  llvm::Value *stamps_, *stamp_, *selection_, *randomState_, *position_;
  llvm::AllocaInst* randomWords_[4] = {};
  std::vector<llvm::Value*> arrays_;
};

}  // namespace

std::unique_ptr<llvm::Module> lowerToIr(const dsl::CheckedProgram& program, const std::string& functionName,
                                        llvm::LLVMContext& context, LoweringStyle style) {
  return Lowering(program, context, functionName, style).run();
}

}  // namespace ails::jit

#include "dsl/DslRuin.h"

#include "dsl/Verifier.h"

#include <algorithm>
#include <iterator>

namespace ails::dsl {

// A verified program has at most kMaxArrays arrays, and bind() gives each a slot of ctx.arrays.
static_assert(sizeof(int) == sizeof(std::int32_t), "RhContext::selection is the solver's selection buffer");
static_assert(kMaxArrays <= static_cast<int>(std::size(RhContext{}.arrays)),
              "the verifier allows more arrays than the runtime context holds");

DslRuin::DslRuin(std::shared_ptr<const CheckedProgram> program, std::unique_ptr<Executable> code,
                 std::vector<ParamValue> params, std::int64_t fuel, std::string label)
    : program_(std::move(program)),
      code_(std::move(code)),
      params_(std::move(params)),
      fuel_(fuel),
      label_(std::move(label)),
      native_(code_->nativeEntry()) {}

// The parts of the context that depend only on the instance and its
// neighbour lists, set when they change (once per run in practice).
void DslRuin::bind(const solver::SolutionView& view) {
  const solver::Instance& instance = *view.instance;
  const std::int64_t numNodes = instance.numNodes();
  boundInstance_ = view.instance;
  boundNeighbours_ = view.neighbours;
  stamps_.assign(numNodes, 0);
  ctx_.stamp = 0;
  pool_.resize(4 * numNodes);
  RhContext& ctx = ctx_;
  ctx.dist = instance.denseDistances();
  ctx.neighbours = view.neighbours->of(0);
  ctx.demand = instance.demands().data();
  ctx.xs = instance.xs();
  ctx.ys = instance.ys();
  ctx.numNodes = numNodes;
  ctx.numCustomers = instance.numCustomers();
  ctx.k = view.neighbours->k();
  ctx.capacity = instance.capacity();
  ctx.fuelBudget = fuel_;
  ctx.params = params_.data();
  ctx.selectedStamp = stamps_.data();
  ctx.pool = pool_.data();
  ctx.poolCapacity = static_cast<std::int64_t>(pool_.size());
  allocateArrays(numNodes);
  host_.instance = view.instance;
  ctx.host = &host_;
}

// Room for `stride` elements per array (node arrays use numNodes of them,
// route arrays numRoutes) and `stride` route centroids.
void DslRuin::allocateArrays(std::int64_t stride) {
  arrayStorage_.assign(static_cast<std::size_t>(program_->program.numArrays * stride), 0);
  for (int a = 0; a < program_->program.numArrays; ++a) ctx_.arrays[a] = arrayStorage_.data() + a * stride;
  centroids_.assign(static_cast<std::size_t>(2 * stride), 0.0);
  ctx_.centroids = centroids_.data();
  ctx_.centroidStamp = 0;
  ctx_.arrayStride = stride;
}

// Only what changes between calls is passed; bind() set the rest. JIT code
// gets it in registers (dsl::NativeEntry); the interpreter reads the context.
// Everything rare (a new instance, the stamps' wrap-around, more routes than
// the arrays hold, a buffer too small, no JIT code) is one test and a call of
// its own, so that the native path saves few registers.
int DslRuin::select(const solver::SolutionView& view, int omega, solver::Random& random,
                    solver::SelectionBuffer& selected) {
  const bool ready = view.instance == boundInstance_ && view.neighbours == boundNeighbours_ &&
                     ctx_.stamp != kLastStamp && view.numRoutes <= ctx_.arrayStride &&
                     selected.capacity() >= view.numCustomers && native_;
  if (!ready) [[unlikely]]
    return prepareAndSelect(view, omega, random, selected);
  return runNative(view, omega, random, selected);
}

inline int DslRuin::runNative(const solver::SolutionView& view, int omega, solver::Random& random,
                              solver::SelectionBuffer& selected) {
  ++ctx_.stamp;  // a new stamp unselects everything
  const RhResult result = native_(&ctx_, &view, omega, &random, selected.data());
  selected.setSize(static_cast<int>(result.count));
  status_ = static_cast<std::int32_t>(result.status);
  if (status_ != 0) [[unlikely]]
    keepFault();
  return status_;
}

int DslRuin::prepareAndSelect(const solver::SolutionView& view, int omega, solver::Random& random,
                              solver::SelectionBuffer& selected) {
  if (view.instance != boundInstance_ || view.neighbours != boundNeighbours_) bind(view);
  if (ctx_.stamp == kLastStamp) restartStamps();
  if (view.numRoutes > ctx_.arrayStride) allocateArrays(view.numRoutes);
  // select() takes distinct customers only, so the selection never outgrows numCustomers.
  selected.reserve(view.numCustomers);
  if (native_) return runNative(view, omega, random, selected);
  ++ctx_.stamp;
  return interpret(view, omega, random, selected);
}

void DslRuin::restartStamps() {
  std::fill(stamps_.begin(), stamps_.end(), 0);
  ctx_.stamp = 0;
  ctx_.centroidStamp = 0;
}

void DslRuin::keepFault() { lastFault_ = lastOutcome(); }

std::int32_t DslRuin::interpret(const solver::SolutionView& view, int omega, solver::Random& random,
                                solver::SelectionBuffer& selected) {
  RhContext& ctx = ctx_;
  host_.random = &random;
  ctx.succ = view.succ;
  ctx.pred = view.pred;
  ctx.routeOf = view.routeOf;
  ctx.routeLoad = view.routeLoad;
  ctx.routeSize = view.routeSize;
  ctx.routeFirst = view.routeFirst;
  ctx.numRoutes = view.numRoutes;
  ctx.position = view.position;
  ctx.omega = omega;
  ctx.selection = selected.data();
  ctx.count = 0;
  ctx.poolSize = 0;
  ctx.offersMade = 0;
  ctx.fuel = fuel_;
  ctx.status = 0;
  ctx.randomState = random.stateWords();
  code_->run(ctx);
  selected.setSize(static_cast<int>(ctx.count));
  status_ = ctx.status;
  if (status_ != 0) keepFault();
  return status_;
}

RunOutcome DslRuin::lastOutcome() const {
  if (status_ == 0) return {RuntimeStatus::Ok, -1, fuel_ - ctx_.fuel};
  return {static_cast<RuntimeStatus>(status_), ctx_.site, fuel_ - ctx_.fuel};
}

std::string DslRuin::describe(const RunOutcome& outcome) const {
  if (outcome.status == RuntimeStatus::Ok) return "ok";
  return siteLocation(*program_, outcome.site) + ": " + statusCode(outcome.status) + " " +
         statusMessage(outcome.status);
}

std::string DslRuin::lastFault() const {
  return lastFault_.status == RuntimeStatus::Ok ? std::string() : describe(lastFault_);
}

}  // namespace ails::dsl

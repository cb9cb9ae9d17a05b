#include "dsl/DslRuin.h"

#include "dsl/Verifier.h"

#include <algorithm>
#include <iterator>

namespace ails::dsl {

// A verified program has at most kMaxArrays arrays, and bind() gives each a slot of ctx.arrays.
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
  stamp_ = 0;
  selection_.assign(numNodes, 0);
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
  ctx.params = params_.data();
  ctx.selectedStamp = stamps_.data();
  ctx.selection = selection_.data();
  ctx.pool = pool_.data();
  ctx.poolCapacity = static_cast<std::int64_t>(pool_.size());
  allocateArrays(numNodes);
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

int DslRuin::select(const solver::SolutionView& view, int omega, solver::Random& random, std::vector<int>& selected) {
  if (view.instance != boundInstance_ || view.neighbours != boundNeighbours_) bind(view);
  // A new stamp unselects everything; on wrap-around the stamps restart.
  if (++stamp_ == 0) {
    std::fill(stamps_.begin(), stamps_.end(), 0);
    stamp_ = 1;
    ctx_.centroidStamp = 0;
  }
  if (view.numRoutes > ctx_.arrayStride) allocateArrays(view.numRoutes);
  host_ = {&random, view.instance};
  RhContext& ctx = ctx_;
  ctx.succ = view.succ;
  ctx.pred = view.pred;
  ctx.routeOf = view.routeOf;
  ctx.routeLoad = view.routeLoad;
  ctx.routeSize = view.routeSize;
  ctx.routeFirst = view.routeFirst;
  ctx.numRoutes = view.numRoutes;
  ctx.position = view.position;
  ctx.omega = omega;
  ctx.stamp = stamp_;
  ctx.count = 0;
  ctx.poolSize = 0;
  ctx.offersMade = 0;
  ctx.fuel = fuel_;
  ctx.status = 0;
  ctx.site = -1;
  ctx.randomState = random.stateWords();

  if (native_)
    native_(&ctx);
  else
    code_->run(ctx);

  selected.insert(selected.end(), ctx.selection, ctx.selection + ctx.count);
  last_ = {static_cast<RuntimeStatus>(ctx.status), ctx.site, fuel_ - ctx.fuel};
  if (ctx.status != 0) lastFault_ = last_;
  return ctx.status;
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

#include "dsl/Runtime.h"

#include "solver/Instance.h"
#include "solver/Random.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ails::dsl {

const char* statusCode(RuntimeStatus status) {
  static const char* const codes[] = {"ok", "R1", "R2", "R3", "R4", "R5", "R6", "R7", "R8"};
  const auto i = static_cast<std::size_t>(status);
  return i < std::size(codes) ? codes[i] : "R?";
}

const char* statusMessage(RuntimeStatus status) {
  switch (status) {
    case RuntimeStatus::Ok: return "ok";
    case RuntimeStatus::FuelExhausted:
      return "loop budget exhausted (a loop that does not end, or too much work per call)";
    case RuntimeStatus::IndexOutOfRange:
      return "array index outside 0..num_customers() (a route array: 0..num_routes()-1)";
    case RuntimeStatus::BadCustomer: return "customer(i) with i outside 0..num_customers()";
    case RuntimeStatus::BadRoute: return "route(i) with i outside 0..num_routes()-1";
    case RuntimeStatus::DepotHasNoRoute: return "the depot has no route, no next and no prev";
    case RuntimeStatus::EmptyRandomRange: return "random_int(lo, hi) with lo > hi";
    case RuntimeStatus::BadNeighbourIndex: return "neighbour(c, i) with i outside 0..num_neighbours()-1";
    case RuntimeStatus::PoolFull: return "too many offer() calls without select_best()";
  }
  return "unknown status";
}

std::int64_t floatToInt(double v) {
  if (std::isnan(v)) return 0;
  if (v >= 9223372036854775807.0) return std::numeric_limits<std::int64_t>::max();
  if (v <= -9223372036854775808.0) return std::numeric_limits<std::int64_t>::min();
  return static_cast<std::int64_t>(v);
}

namespace {

// Takes `cost` from the fuel; when there is not that much, faults R1 at `site` with the fuel at 0.
bool charge(RhContext& ctx, std::int64_t cost, std::int32_t site) {
  if (ctx.fuel < cost) {
    ctx.fuel = 0;
    fault(ctx, RuntimeStatus::FuelExhausted, site);
    return false;
  }
  ctx.fuel -= cost;
  return true;
}

void computeCentroids(RhContext& ctx) {
  double* sums = ctx.centroids;
  std::fill(sums, sums + 2 * ctx.numRoutes, 0.0);
  if (!ctx.xs || !ctx.ys) return;
  for (std::int64_t c = 1; c <= ctx.numCustomers; ++c) {
    const std::int32_t r = ctx.routeOf[c];
    if (r < 0) continue;  // not routed
    sums[2 * r] += ctx.xs[c];
    sums[2 * r + 1] += ctx.ys[c];
  }
  for (std::int64_t r = 0; r < ctx.numRoutes; ++r) {
    if (ctx.routeSize[r] == 0) continue;
    sums[2 * r] /= ctx.routeSize[r];
    sums[2 * r + 1] /= ctx.routeSize[r];
  }
}

}  // namespace

extern "C" {

std::int64_t ails_rh_random_below(RhContext* ctx, std::int64_t bound) {
  // Lemire's multiply-shift, as solver::Random::below, so that the .rh
  // versions of the built-ins draw exactly what the C++ ones draw.
  const std::uint64_t r = ctx->host->random->next();
  return static_cast<std::int64_t>((static_cast<unsigned __int128>(r) * static_cast<std::uint64_t>(bound)) >> 64);
}

std::int64_t ails_rh_random_int(RhContext* ctx, std::int64_t lo, std::int64_t hi, std::int32_t site) {
  if (lo > hi) {
    fault(*ctx, RuntimeStatus::EmptyRandomRange, site);
    return lo;
  }
  const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo) + 1;
  const std::uint64_t r = ctx->host->random->next();
  const std::uint64_t offset =
      span == 0 ? r : static_cast<std::uint64_t>((static_cast<unsigned __int128>(r) * span) >> 64);
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + offset);
}

double ails_rh_random_float(RhContext* ctx) { return ctx->host->random->uniform(); }

double ails_rh_dist_computed(RhContext* ctx, std::int64_t a, std::int64_t b) {
  return ctx->host->instance->dist(static_cast<int>(a), static_cast<int>(b));
}

void ails_rh_offer(RhContext* ctx, std::int64_t customer, double priority, std::int32_t site) {
  if (ctx->poolSize >= ctx->poolCapacity) {
    fault(*ctx, RuntimeStatus::PoolFull, site);
    return;
  }
  ctx->pool[ctx->poolSize++] = {priority, ctx->offersMade++, static_cast<std::int32_t>(customer)};
}

std::int64_t ails_rh_select_best(RhContext* ctx, std::int64_t k) {
  RhOffer* begin = ctx->pool;
  RhOffer* end = ctx->pool + ctx->poolSize;
  // Highest priority first; NaN priorities last; ties by offer order.
  const auto before = [](const RhOffer& a, const RhOffer& b) {
    const bool aNan = std::isnan(a.priority), bNan = std::isnan(b.priority);
    if (aNan != bNan) return bNan;
    if (!aNan && a.priority != b.priority) return a.priority > b.priority;
    return a.order < b.order;
  };
  std::sort(begin, end, before);
  std::int64_t taken = 0;
  for (RhOffer* o = begin; o != end && taken < k; ++o)
    if (selectCustomer(*ctx, o->customer)) ++taken;
  ctx->poolSize = 0;
  return taken;
}

void ails_rh_fill(RhContext* ctx, std::int32_t array, std::uint64_t bits) {
  std::fill(ctx->arrays[array], ctx->arrays[array] + ctx->numNodes, bits);
}

void ails_rh_fill_routes(RhContext* ctx, std::int32_t array, std::uint64_t bits) {
  std::fill(ctx->arrays[array], ctx->arrays[array] + ctx->numRoutes, bits);
}

void ails_rh_fill_array(RhContext* ctx, std::int32_t array, std::uint64_t bits, std::int32_t routeArray,
                        std::int32_t site) {
  const std::int64_t size = routeArray ? ctx->numRoutes : ctx->numNodes;
  if (!charge(*ctx, 1 + size / 8, site)) return;
  std::fill(ctx->arrays[array], ctx->arrays[array] + size, bits);
}

std::int64_t ails_rh_random_unselected(RhContext* ctx, std::int32_t site) {
  const std::int64_t n = ctx->numCustomers;
  const std::int64_t unselected = n - ctx->count;
  if (unselected <= 0) return 0;
  // Each draw is uniform over 1..n, so an accepted one is uniform over the
  // unselected; after kDraws misses, one draw over the unselected and a scan.
  constexpr int kDraws = 4;
  for (int t = 0; t < kDraws; ++t) {
    const std::int64_t c = 1 + ails_rh_random_below(ctx, n);
    if (ctx->selectedStamp[c] != ctx->stamp) return c;
  }
  if (!charge(*ctx, 1 + n / 4, site)) return 0;
  std::int64_t skip = ails_rh_random_below(ctx, unselected);
  for (std::int64_t c = 1; c <= n; ++c)
    if (ctx->selectedStamp[c] != ctx->stamp && skip-- == 0) return c;
  return 0;  // not reached: count() counts the selected customers exactly
}

double ails_rh_route_centroid(RhContext* ctx, std::int64_t route, std::int32_t axis, std::int32_t site) {
  if (ctx->centroidStamp != ctx->stamp) {
    if (!charge(*ctx, 1 + ctx->numCustomers / 2, site)) return 0.0;
    computeCentroids(*ctx);
    ctx->centroidStamp = ctx->stamp;
  }
  return ctx->centroids[2 * route + axis];
}

double ails_rh_exp(double a) { return std::exp(a); }
double ails_rh_log(double a) { return std::log(a); }
double ails_rh_pow(double a, double b) { return std::pow(a, b); }
double ails_rh_atan2(double y, double x) { return std::atan2(y, x); }
double ails_rh_floor(double a) { return std::floor(a); }
double ails_rh_ceil(double a) { return std::ceil(a); }
double ails_rh_sin(double a) { return std::sin(a); }
double ails_rh_cos(double a) { return std::cos(a); }
double ails_rh_tan(double a) { return std::tan(a); }

}  // extern "C"

}  // namespace ails::dsl

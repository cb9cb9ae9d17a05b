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
    case RuntimeStatus::IndexOutOfRange: return "array index outside 0..num_customers()";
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

double ails_rh_exp(double a) { return std::exp(a); }
double ails_rh_log(double a) { return std::log(a); }
double ails_rh_pow(double a, double b) { return std::pow(a, b); }
double ails_rh_atan2(double y, double x) { return std::atan2(y, x); }
double ails_rh_floor(double a) { return std::floor(a); }
double ails_rh_ceil(double a) { return std::ceil(a); }

}  // extern "C"

}  // namespace ails::dsl

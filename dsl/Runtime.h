#pragma once
// The runtime ABI shared by the interpreter and the JIT: the context a
// heuristic runs against (the solver's flat arrays, the selection, the fuel)
// and the runtime functions below. The JIT exposes to generated code those of
// them it calls (jit/Jit.cpp, runtimeSymbols) and memset, memcpy and memmove;
// JIT code draws random numbers inline except in large programs, which call
// ails_rh_random_below and ails_rh_random_float as the interpreter does. Generated code reads RhContext through
// offsetof (jit/Lowering.cpp), so it must stay a standard-layout struct.

#include "dsl/ParamValue.h"

#include <cstdint>

namespace ails::solver {
class Instance;
class Random;
}  // namespace ails::solver

namespace ails::dsl {

enum class RuntimeStatus : std::int32_t {
  Ok = 0,
  FuelExhausted = 1,      // R1: the fuel ran out (dsl/FuelCost.h)
  IndexOutOfRange = 2,    // R2: an array index outside 0..n (a route array: 0..numRoutes-1)
  BadCustomer = 3,        // R3: customer(i) with i outside 0..n
  BadRoute = 4,           // R4: route(i) with i outside 0..num_routes()-1
  DepotHasNoRoute = 5,    // R5: route_of, next or prev of the depot
  EmptyRandomRange = 6,   // R6: random_int(lo, hi) with lo > hi
  BadNeighbourIndex = 7,  // R7: neighbour(c, i) with i outside 0..k-1
  PoolFull = 8,           // R8: too many offer() calls before select_best()
};

const char* statusCode(RuntimeStatus status);     // "R1"
const char* statusMessage(RuntimeStatus status);  // what it means

struct RhOffer {
  double priority;
  std::int64_t order;  // ties go to the first offered
  std::int32_t customer;
};

struct RhHost {
  ails::solver::Random* random;
  const ails::solver::Instance* instance;
};

constexpr int kRuntimeMaxArrays = 8;

extern "C" {

// For JIT code, DslRuin sets only what bind() sets and the stamp: the
// per-call fields (succ ... routeFirst, numRoutes, omega, selection, count,
// poolSize, offersMade, fuel, status, randomState, host->random) are the
// interpreter's. JIT code has them as values (jit/README.md, "The entry and
// the call"); a runtime function it calls that reads one of them must be
// passed it, or have the lowering store it (jit/Lowering.cpp, RuntimeReads).
struct RhContext {
  // The read-only solution view. dist is the dense row-major matrix of
  // numNodes^2 entries, or null when the instance computes distances.
  const double* dist;
  const std::int32_t* neighbours;  // numNodes rows of k customers
  const std::int32_t* succ;
  const std::int32_t* pred;
  const std::int32_t* routeOf;
  const std::int32_t* routeLoad;
  const std::int32_t* routeSize;
  const std::int32_t* routeFirst;
  const std::int32_t* demand;
  const double* xs;  // null without coordinates
  const double* ys;
  std::int64_t numNodes;
  std::int64_t numCustomers;
  std::int64_t numRoutes;
  std::int64_t k;
  double capacity;
  std::int64_t omega;
  const ParamValue* params;  // the declared parameters, in order: an int64 or a double each

  // The selection: node c is selected when selectedStamp[c] == stamp (a new
  // stamp per call, so nothing is cleared between calls); the chosen
  // customers in order, in the solver's SelectionBuffer (no copy).
  std::uint32_t* selectedStamp;
  std::uint32_t stamp;
  std::int32_t* selection;
  std::int64_t count;

  // The candidate pool of offer() / select_best().
  RhOffer* pool;
  std::int64_t poolSize;
  std::int64_t poolCapacity;
  std::int64_t offersMade;

  // Array storage: numNodes 8-byte elements each (int64, double or 0/1).
  std::uint64_t* arrays[kRuntimeMaxArrays];

  std::int64_t fuelBudget;  // fuel per call, where JIT code starts (set once)
  std::int64_t fuel;        // fuel left (dsl/FuelCost.h)
  std::int32_t status;      // RuntimeStatus
  std::int32_t site;        // Program::sites index of the fault
  RhHost* host;
  std::uint64_t* randomState;  // the host stream's xoshiro256** words, drawn inline by JIT code

  // Array storage holds arrayStride >= max(numNodes, numRoutes) elements per array.
  std::int64_t arrayStride;
  const std::int32_t* position;  // 0-based place of each customer in its route
  // Two per route (x, y), computed on first use in a call: valid when centroidStamp == stamp.
  double* centroids;
  std::uint32_t centroidStamp;
};

// What JIT code returns, in two registers: the selection's size and the status.
struct RhResult {
  std::int64_t count;
  std::int64_t status;
};

std::int64_t ails_rh_random_below(RhContext* ctx, std::int64_t bound);
std::int64_t ails_rh_random_int(RhContext* ctx, std::int64_t lo, std::int64_t hi, std::int32_t site);
double ails_rh_random_float(RhContext* ctx);
double ails_rh_dist_computed(RhContext* ctx, std::int64_t a, std::int64_t b);
void ails_rh_offer(RhContext* ctx, std::int64_t customer, double priority, std::int32_t site);
std::int64_t ails_rh_select_best(RhContext* ctx, std::int64_t k);
void ails_rh_fill(RhContext* ctx, std::int32_t array, std::uint64_t bits);
void ails_rh_fill_routes(RhContext* ctx, std::int32_t array, std::uint64_t bits);
// The work-sized built-ins: each charges its work to ctx->fuel where it does it
// (fault R1 at `site` when the fuel runs out), and so must be called with the fuel,
// the count and the random stream's state in the context.
void ails_rh_fill_array(RhContext* ctx, std::int32_t array, std::uint64_t bits, std::int32_t routeArray,
                        std::int32_t site);
std::int64_t ails_rh_random_unselected(RhContext* ctx, std::int32_t site);
double ails_rh_route_centroid(RhContext* ctx, std::int64_t route, std::int32_t axis, std::int32_t site);
double ails_rh_exp(double a);
double ails_rh_log(double a);
double ails_rh_pow(double a, double b);
double ails_rh_atan2(double y, double x);
double ails_rh_floor(double a);
double ails_rh_ceil(double a);
double ails_rh_sin(double a);
double ails_rh_cos(double a);
double ails_rh_tan(double a);
}

// The operations both back ends must compute identically.
constexpr double kPi = 3.141592653589793;
std::int64_t floatToInt(double v);  // truncation; NaN is 0; out of range saturates
inline std::int64_t wrappingDiv(std::int64_t a, std::int64_t b) {
  if (b == 0) return 0;
  if (b == -1) return static_cast<std::int64_t>(0ULL - static_cast<std::uint64_t>(a));
  return a / b;
}
inline std::int64_t wrappingRem(std::int64_t a, std::int64_t b) {
  if (b == 0 || b == -1) return 0;
  return a % b;
}
// min and max of floats, defined for NaN and signed zeros so that both back
// ends agree bit for bit: a NaN operand yields the other one.
inline double floatMin(double a, double b) { return (b < a || a != a) ? b : a; }
inline double floatMax(double a, double b) { return (b > a || a != a) ? b : a; }
inline bool selectCustomer(RhContext& ctx, std::int64_t c) {
  if (c == 0 || ctx.selectedStamp[c] == ctx.stamp) return false;
  ctx.selectedStamp[c] = ctx.stamp;
  ctx.selection[ctx.count++] = static_cast<std::int32_t>(c);
  return true;
}
inline void fault(RhContext& ctx, RuntimeStatus status, std::int32_t site) {
  ctx.status = static_cast<std::int32_t>(status);
  ctx.site = site;
}

}  // namespace ails::dsl

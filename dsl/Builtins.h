#pragma once
// The built-in functions of the .rh language: one table that the checker
// resolves calls against, the back ends dispatch on, and the prompts' language
// reference is generated from.

#include "dsl/Types.h"

#include <cstdint>
#include <string_view>
#include <vector>

namespace ails::dsl {

enum class BuiltinId : std::uint8_t {
  // the instance and the current solution
  NumCustomers,
  NumRoutes,
  Capacity,
  Dist,
  Demand,
  X,
  Y,
  Depot,
  IsDepot,
  RouteOf,
  Next,
  Prev,
  First,
  Position,
  RouteLoad,
  RouteSize,
  AvgRouteSize,
  RouteCentroidX,
  RouteCentroidY,
  Neighbour,
  NumNeighbours,
  // the solver's random stream
  RandomCustomer,
  RandomInt,
  RandomFloat,
  RandomRoute,
  RandomUnselected,
  // the selection
  Select,
  Selected,
  Count,
  Offer,
  SelectBest,
  // math and conversions
  Min,
  Max,
  Abs,
  Sqrt,
  Exp,
  Log,
  Pow,
  Floor,
  Ceil,
  Atan2,
  Sin,
  Cos,
  Tan,
  Pi,
  ToInt,
  ToFloat,
  ToCustomer,
  ToRoute,
  // storage
  Array,
  RouteArray,
  Fill,
};

// Parameter kinds beyond plain types.
enum class ParamKind : std::uint8_t {
  Exact,    // exactly `type` (an int is accepted where a float is wanted)
  Number,   // int or float; min/max/abs return int when every argument is int
  Scalar,   // int, float, bool, customer or route (int(x))
  Element,  // int, float or bool (array(init))
  Array,    // an array variable, node or route (fill(a, value))
};

struct BuiltinParam {
  ParamKind kind;
  Type type;  // for Exact
};

struct Builtin {
  std::string_view name;
  BuiltinId id;
  std::vector<BuiltinParam> params;
  Type result;                 // for Number-kind built-ins: the result when any argument is a float
  std::string_view signature;  // as the language reference shows it
  std::string_view doc;
};

const std::vector<Builtin>& builtins();
const Builtin* findBuiltin(std::string_view name);
const Builtin& builtin(BuiltinId id);

// The loop sources of `for x in SOURCE(...)`.
struct LoopSourceInfo {
  std::string_view name;
  std::vector<Type> params;
  Type element;
  std::string_view signature;
  std::string_view doc;
};
const std::vector<LoopSourceInfo>& loopSources();

}  // namespace ails::dsl

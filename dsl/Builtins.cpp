#include "dsl/Builtins.h"

#include <algorithm>

namespace ails::dsl {
namespace {

BuiltinParam exact(Type t) { return {ParamKind::Exact, t}; }
const BuiltinParam kNumber{ParamKind::Number, Type::Float};
const BuiltinParam kScalar{ParamKind::Scalar, Type::Int};
const BuiltinParam kElement{ParamKind::Element, Type::Int};
const BuiltinParam kArray{ParamKind::Array, Type::Error};
const BuiltinParam kCustomer = exact(Type::Customer);
const BuiltinParam kRoute = exact(Type::Route);
const BuiltinParam kInt = exact(Type::Int);
const BuiltinParam kFloat = exact(Type::Float);

}  // namespace

const std::vector<Builtin>& builtins() {
  using B = BuiltinId;
  using T = Type;
  // One built-in per row, so that the table reads as one.
  // clang-format off
  static const std::vector<Builtin> table = {
      {"num_customers", B::NumCustomers, {}, T::Int, "num_customers() -> int", "number of customers n (ids 1..n)"},
      {"num_routes", B::NumRoutes, {}, T::Int, "num_routes() -> int", "number of routes in the current solution"},
      {"capacity", B::Capacity, {}, T::Float, "capacity() -> float", "vehicle capacity"},
      {"dist", B::Dist, {kCustomer, kCustomer}, T::Float, "dist(a: customer, b: customer) -> float",
       "travel distance between two nodes (the depot included)"},
      {"demand", B::Demand, {kCustomer}, T::Float, "demand(c: customer) -> float", "demand of a customer (0 for the depot)"},
      {"x", B::X, {kCustomer}, T::Float, "x(c: customer) -> float", "x coordinate (0 when the instance has none)"},
      {"y", B::Y, {kCustomer}, T::Float, "y(c: customer) -> float", "y coordinate (0 when the instance has none)"},
      {"depot", B::Depot, {}, T::Customer, "depot() -> customer", "the depot node (id 0)"},
      {"is_depot", B::IsDepot, {kCustomer}, T::Bool, "is_depot(c: customer) -> bool", "whether c is the depot"},
      {"route_of", B::RouteOf, {kCustomer}, T::Route, "route_of(c: customer) -> route",
       "the route serving c (fault R5 for the depot)"},
      {"next", B::Next, {kCustomer}, T::Customer, "next(c: customer) -> customer",
       "the node after c on its route: the depot after the last customer (fault R5 for the depot)"},
      {"prev", B::Prev, {kCustomer}, T::Customer, "prev(c: customer) -> customer",
       "the node before c on its route: the depot before the first customer (fault R5 for the depot)"},
      {"first", B::First, {kRoute}, T::Customer, "first(r: route) -> customer", "the first customer of a route"},
      {"position", B::Position, {kCustomer}, T::Int, "position(c: customer) -> int",
       "0-based place of c in its route: 0 for first(route_of(c)), route_size(route_of(c))-1 for the last "
       "(fault R5 for the depot)"},
      {"route_load", B::RouteLoad, {kRoute}, T::Float, "route_load(r: route) -> float", "total demand on a route"},
      {"route_size", B::RouteSize, {kRoute}, T::Int, "route_size(r: route) -> int", "number of customers on a route"},
      {"avg_route_size", B::AvgRouteSize, {}, T::Float, "avg_route_size() -> float",
       "average number of customers per route"},
      {"route_centroid_x", B::RouteCentroidX, {kRoute}, T::Float, "route_centroid_x(r: route) -> float",
       "mean x of the route's customers (0 for an empty route, or an instance without coordinates); the first "
       "route_centroid_x or route_centroid_y of a call computes every route's centroid, charging "
       "1 + num_customers()/2 fuel (fault R1 when that runs out)"},
      {"route_centroid_y", B::RouteCentroidY, {kRoute}, T::Float, "route_centroid_y(r: route) -> float",
       "mean y of the route's customers, as route_centroid_x"},
      {"neighbour", B::Neighbour, {kCustomer, kInt}, T::Customer, "neighbour(c: customer, i: int) -> customer",
       "the i-th nearest customer of c, i in 0..num_neighbours()-1 (fault R7 otherwise)"},
      {"num_neighbours", B::NumNeighbours, {}, T::Int, "num_neighbours() -> int",
       "length of every neighbour list"},
      {"random_customer", B::RandomCustomer, {}, T::Customer, "random_customer() -> customer",
       "a uniformly random customer (selected or not)"},
      {"random_int", B::RandomInt, {kInt, kInt}, T::Int, "random_int(lo: int, hi: int) -> int",
       "uniform in lo..hi, both included (fault R6 when lo > hi)"},
      {"random_float", B::RandomFloat, {}, T::Float, "random_float() -> float", "uniform in [0, 1)"},
      {"random_route", B::RandomRoute, {}, T::Route, "random_route() -> route", "a uniformly random route"},
      {"random_unselected", B::RandomUnselected, {}, T::Customer, "random_unselected() -> customer",
       "a uniformly random customer among those not selected yet; the depot when every customer is selected "
       "(select(depot()) is false, is_depot tells). Up to 4 draws like random_customer(); when all 4 hit selected "
       "customers, one more draw and a scan of the customers, charging 1 + num_customers()/4 fuel "
       "(fault R1 when that runs out)"},
      {"select", B::Select, {kCustomer}, T::Bool, "select(c: customer) -> bool",
       "adds c to the selection; false (and no change) when c is the depot or already selected"},
      {"selected", B::Selected, {kCustomer}, T::Bool, "selected(c: customer) -> bool", "whether c is selected"},
      {"count", B::Count, {}, T::Int, "count() -> int", "number of customers selected so far"},
      {"offer", B::Offer, {kCustomer, kFloat}, T::Void, "offer(c: customer, priority: float)",
       "puts c in the candidate pool with a priority (fault R8 beyond 4(n+1) offers between select_best calls)"},
      {"select_best", B::SelectBest, {kInt}, T::Int, "select_best(k: int) -> int",
       "selects up to k pooled, unselected customers by decreasing priority (ties: first offered), "
       "empties the pool, returns how many were selected"},
      {"min", B::Min, {kNumber, kNumber}, T::Float, "min(a, b)", "smaller of two numbers (int if both are int)"},
      {"max", B::Max, {kNumber, kNumber}, T::Float, "max(a, b)", "larger of two numbers (int if both are int)"},
      {"abs", B::Abs, {kNumber}, T::Float, "abs(a)", "absolute value (int for an int)"},
      {"sqrt", B::Sqrt, {kFloat}, T::Float, "sqrt(a: float) -> float", "square root (NaN below 0)"},
      {"exp", B::Exp, {kFloat}, T::Float, "exp(a: float) -> float", "e to the power a"},
      {"log", B::Log, {kFloat}, T::Float, "log(a: float) -> float", "natural logarithm (-inf at 0, NaN below)"},
      {"pow", B::Pow, {kFloat, kFloat}, T::Float, "pow(a: float, b: float) -> float", "a to the power b"},
      {"floor", B::Floor, {kFloat}, T::Float, "floor(a: float) -> float", "largest integer value not above a"},
      {"ceil", B::Ceil, {kFloat}, T::Float, "ceil(a: float) -> float", "smallest integer value not below a"},
      {"atan2", B::Atan2, {kFloat, kFloat}, T::Float, "atan2(y: float, x: float) -> float",
       "angle of (x, y) in radians, in [-pi, pi]"},
      {"sin", B::Sin, {kFloat}, T::Float, "sin(a: float) -> float", "sine of a, in radians"},
      {"cos", B::Cos, {kFloat}, T::Float, "cos(a: float) -> float", "cosine of a, in radians"},
      {"tan", B::Tan, {kFloat}, T::Float, "tan(a: float) -> float", "tangent of a, in radians"},
      {"pi", B::Pi, {}, T::Float, "pi() -> float", "the constant pi, 3.141592653589793"},
      {"int", B::ToInt, {kScalar}, T::Int, "int(a) -> int",
       "a float truncated toward zero (NaN is 0, out of range saturates), a customer's or route's id, a bool as 0/1"},
      {"float", B::ToFloat, {kNumber}, T::Float, "float(a) -> float", "an int as a float"},
      {"customer", B::ToCustomer, {kInt}, T::Customer, "customer(i: int) -> customer",
       "the node with id i, 0..n (fault R3 otherwise)"},
      {"route", B::ToRoute, {kInt}, T::Route, "route(i: int) -> route",
       "the route with index i, 0..num_routes()-1 (fault R4 otherwise)"},
      {"array", B::Array, {kElement}, T::Error, "array(init) -> array",
       "an array with one element per node (indices 0..n, by customer or int), every element init; "
       "only at the top level of the heuristic, at most 8 arrays of both kinds together "
       "(fault R2 on an index out of range)"},
      {"route_array", B::RouteArray, {kElement}, T::Error, "route_array(init) -> route array",
       "an array with one element per route of the current solution (indices 0..num_routes()-1, by route or "
       "int), every element init; only at the top level of the heuristic, at most 8 arrays of both kinds "
       "together (fault R2 on an index out of range)"},
      {"fill", B::Fill, {kArray, kElement}, T::Void, "fill(a: array, value)",
       "sets every element of a (a node or route array) to value, which has a's element type; charges "
       "1 + (number of elements)/8 fuel (fault R1 when that runs out, a unchanged)"},
  };
  // clang-format on
  return table;
}

const Builtin* findBuiltin(std::string_view name) {
  const auto& table = builtins();
  const auto it = std::find_if(table.begin(), table.end(), [&](const Builtin& b) { return b.name == name; });
  return it == table.end() ? nullptr : &*it;
}

const Builtin& builtin(BuiltinId id) {
  const auto& table = builtins();
  return *std::find_if(table.begin(), table.end(), [&](const Builtin& b) { return b.id == id; });
}

const std::vector<LoopSourceInfo>& loopSources() {
  static const std::vector<LoopSourceInfo> table = {
      {"neighbours",
       {Type::Customer},
       Type::Customer,
       "for c in neighbours(x: customer)",
       "the customers nearest to x, nearest first (num_neighbours() of them)"},
      {"customers", {}, Type::Customer, "for c in customers()", "every customer, by id 1..n"},
      {"route_customers",
       {Type::Route},
       Type::Customer,
       "for c in route_customers(r: route)",
       "the customers of route r from first to last"},
      {"range", {Type::Int, Type::Int}, Type::Int, "for i in range(lo: int, hi: int)", "lo, lo+1, ..., hi-1"},
  };
  return table;
}

}  // namespace ails::dsl

#pragma once
// The value types of the .rh language.

#include <cstdint>
#include <string>

namespace ails::dsl {

enum class Type : std::uint8_t {
  Error,  // already reported; suppresses follow-on errors
  Void,
  Int,    // 64-bit, wrapping
  Float,  // IEEE double
  Bool,
  Customer,  // a node id 0..n (0 is the depot)
  Route,     // a route index 0..numRoutes-1
  IntArray,
  FloatArray,
  BoolArray,  // instance-sized, indexed by customer or int
  RouteIntArray,
  RouteFloatArray,
  RouteBoolArray,  // one element per route of the call, indexed by route or int
};

const char* typeName(Type type);
// How a helper's parameter of this type is written: "float", "array(float)".
std::string typeSpelling(Type type);
// "an int", "a float": for messages.
std::string withArticle(Type type);
inline bool isRouteArray(Type t) {
  return t == Type::RouteIntArray || t == Type::RouteFloatArray || t == Type::RouteBoolArray;
}
inline bool isArray(Type t) {
  return t == Type::IntArray || t == Type::FloatArray || t == Type::BoolArray || isRouteArray(t);
}
inline bool isNumeric(Type t) { return t == Type::Int || t == Type::Float; }
Type elementType(Type array);
Type arrayOf(Type element);       // the node array of that element type
Type routeArrayOf(Type element);  // the route array of that element type

}  // namespace ails::dsl

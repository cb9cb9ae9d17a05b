#include "dsl/Types.h"

namespace ails::dsl {

const char* typeName(Type type) {
  switch (type) {
    case Type::Error: return "<error>";
    case Type::Void: return "nothing";
    case Type::Int: return "int";
    case Type::Float: return "float";
    case Type::Bool: return "bool";
    case Type::Customer: return "customer";
    case Type::Route: return "route";
    case Type::IntArray: return "int array";
    case Type::FloatArray: return "float array";
    case Type::BoolArray: return "bool array";
    case Type::RouteIntArray: return "route int array";
    case Type::RouteFloatArray: return "route float array";
    case Type::RouteBoolArray: return "route bool array";
  }
  return "?";
}

std::string typeSpelling(Type type) {
  if (!isArray(type)) return typeName(type);
  return std::string(isRouteArray(type) ? "route_array(" : "array(") + typeName(elementType(type)) + ")";
}

std::string withArticle(Type type) {
  const std::string name = typeName(type);
  return (name[0] == 'i' ? "an " : "a ") + name;
}

Type elementType(Type array) {
  switch (array) {
    case Type::IntArray:
    case Type::RouteIntArray: return Type::Int;
    case Type::FloatArray:
    case Type::RouteFloatArray: return Type::Float;
    case Type::BoolArray:
    case Type::RouteBoolArray: return Type::Bool;
    default: return Type::Error;
  }
}

Type arrayOf(Type element) {
  switch (element) {
    case Type::Int: return Type::IntArray;
    case Type::Float: return Type::FloatArray;
    case Type::Bool: return Type::BoolArray;
    default: return Type::Error;
  }
}

Type routeArrayOf(Type element) {
  switch (element) {
    case Type::Int: return Type::RouteIntArray;
    case Type::Float: return Type::RouteFloatArray;
    case Type::Bool: return Type::RouteBoolArray;
    default: return Type::Error;
  }
}

}  // namespace ails::dsl

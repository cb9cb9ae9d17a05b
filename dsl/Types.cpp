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
  }
  return "?";
}

std::string typeSpelling(Type type) {
  return isArray(type) ? std::string("array(") + typeName(elementType(type)) + ")" : typeName(type);
}

std::string withArticle(Type type) {
  const std::string name = typeName(type);
  return (name[0] == 'i' ? "an " : "a ") + name;
}

Type elementType(Type array) {
  switch (array) {
    case Type::IntArray: return Type::Int;
    case Type::FloatArray: return Type::Float;
    case Type::BoolArray: return Type::Bool;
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

}  // namespace ails::dsl

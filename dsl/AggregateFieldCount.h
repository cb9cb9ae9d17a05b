#pragma once
// The number of members of an aggregate, at compile time: the most
// initializers `T{...}` accepts. Code that must handle every member of a
// struct (a deep copy, a comparison) asserts the count it was written for, so
// that a new member breaks the build there instead of being silently skipped.

#include <cstddef>
#include <type_traits>

namespace ails::dsl {

namespace detail {
// Converts to any member type, so it can stand for any initializer.
struct AnyInitializer {
  template <class T>
  operator T() const;
};
}  // namespace detail

template <class T, class... Initializers>
consteval std::size_t aggregateFieldCount() {
  static_assert(std::is_aggregate_v<T>, "the count needs an aggregate: no constructors, no private members");
  if constexpr (requires { T{Initializers{}..., detail::AnyInitializer{}}; }) {
    return aggregateFieldCount<T, Initializers..., detail::AnyInitializer>();
  } else {
    return sizeof...(Initializers);
  }
}

}  // namespace ails::dsl

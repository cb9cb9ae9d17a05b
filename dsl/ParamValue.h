#pragma once
// The value of a declared parameter, in the 8 bytes the runtime reads
// (RhContext::params): an int's int64 or a float's IEEE bits. An int never
// passes through a double, so every 64-bit default and setting is exact.

#include <bit>
#include <cstdint>

namespace ails::dsl {

class ParamValue {
 public:
  ParamValue() = default;
  static ParamValue ofInt(std::int64_t v) { return ParamValue(static_cast<std::uint64_t>(v)); }
  static ParamValue ofFloat(double v) { return ParamValue(std::bit_cast<std::uint64_t>(v)); }

  std::int64_t asInt() const { return static_cast<std::int64_t>(bits_); }
  double asFloat() const { return std::bit_cast<double>(bits_); }

  bool operator==(const ParamValue&) const = default;  // bit for bit

 private:
  explicit ParamValue(std::uint64_t bits) : bits_(bits) {}
  std::uint64_t bits_ = 0;
};

static_assert(sizeof(ParamValue) == 8, "generated code reads parameters as 8-byte slots");

}  // namespace ails::dsl

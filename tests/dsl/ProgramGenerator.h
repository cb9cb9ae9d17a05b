#pragma once
// Random well-typed .rh programs for the differential tests (interpreter vs
// JIT) and the grammar test: every built-in, every loop source, faults that
// happen only on some solution states, loops that may exhaust their fuel.

#include <cstdint>
#include <string>

namespace ails::test {

std::string generateProgram(std::uint64_t seed);

}  // namespace ails::test

#pragma once
// Random well-typed .rh programs for the differential tests (interpreter vs
// JIT) and the grammar test: every built-in, every loop source, faults that
// happen only on some solution states, loops that may exhaust their fuel.

#include <cstdint>
#include <string>

namespace ails::test {

// Where the generator's decisions come from: a seeded random stream, or the
// bytes of a fuzz input (tests/fuzz), so that a mutated input is a mutated program.
class GeneratorChoices {
 public:
  virtual ~GeneratorChoices() = default;
  // In [0, bound), bound > 0.
  virtual int below(int bound) = 0;
};

std::string generateProgram(std::uint64_t seed);
std::string generateProgram(GeneratorChoices& choices);

}  // namespace ails::test

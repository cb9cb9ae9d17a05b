#pragma once
// The program generator's decisions read from a fuzz input, one byte per
// decision (two for bounds above 256): a mutated input is a locally mutated
// program. An exhausted input answers 0, the generator's shortest choice, so
// every input yields a program.

#include "tests/dsl/ProgramGenerator.h"

#include <cstddef>
#include <cstdint>

namespace ails::test {

class ByteChoices : public GeneratorChoices {
 public:
  ByteChoices(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  int below(int bound) override;

 private:
  unsigned next();

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t used_ = 0;
};

}  // namespace ails::test

#include "tests/fuzz/ByteChoices.h"

namespace ails::test {

unsigned ByteChoices::next() { return used_ < size_ ? data_[used_++] : 0u; }

int ByteChoices::below(int bound) {
  if (bound <= 1) return 0;
  unsigned value = next();
  if (bound > 256) value = value << 8 | next();
  return static_cast<int>(value % static_cast<unsigned>(bound));
}

}  // namespace ails::test

// ByteChoices: one byte per decision, 0 once the input is used up, and the
// program generator driven by it yields a checked program for any bytes.

#include "solver/Random.h"
#include "tests/dsl/DslTestSupport.h"
#include "tests/fuzz/ByteChoices.h"

#include <gtest/gtest.h>

#include <vector>

namespace ails::test {
namespace {

TEST(ByteChoicesTest, ReadsOneByteBelow257AndTwoAboveThenZeros) {
  const std::vector<std::uint8_t> bytes = {7, 200, 1, 44, 9};
  ByteChoices choices(bytes.data(), bytes.size());
  EXPECT_EQ(choices.below(5), 2);       // 7 % 5
  EXPECT_EQ(choices.below(256), 200);   // one byte
  EXPECT_EQ(choices.below(1000), 300);  // (1 << 8 | 44) % 1000
  EXPECT_EQ(choices.below(1), 0);       // no choice, no byte
  EXPECT_EQ(choices.below(10), 9);
  EXPECT_EQ(choices.below(10), 0);  // used up
}

TEST(ByteChoicesTest, EveryInputGeneratesACheckedProgram) {
  std::vector<std::vector<std::uint8_t>> inputs = {{}, std::vector<std::uint8_t>(600, 0xff)};
  solver::Random random(11);
  for (int i = 0; i < 300; ++i) {
    std::vector<std::uint8_t> bytes(random.below(800));
    for (auto& b : bytes) b = static_cast<std::uint8_t>(random.below(256));
    inputs.push_back(std::move(bytes));
  }
  for (const auto& bytes : inputs) {
    ByteChoices choices(bytes.data(), bytes.size());
    const std::string source = generateProgram(choices);
    std::string errors;
    EXPECT_TRUE(compileText(source, &errors)) << errors << source;
  }
}

}  // namespace
}  // namespace ails::test

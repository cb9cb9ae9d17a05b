#include "solver/SelectionBuffer.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using solver::SelectionBuffer;

TEST(SelectionBuffer, KeepsItsStorageBetweenCallsAndGrowsOnlyWhenAsked) {
  SelectionBuffer buffer;
  buffer.reserve(50);
  const int* storage = buffer.data();
  for (int call = 0; call < 3; ++call) {
    buffer.clear();
    for (int c = 1; c <= 50; ++c) buffer.push_back(c);
    EXPECT_EQ(buffer.size(), 50u);
    EXPECT_EQ(buffer.data(), storage) << "a full selection moved the storage";
  }
  buffer.reserve(10);
  EXPECT_EQ(buffer.data(), storage);
  EXPECT_EQ(buffer.size(), 50u) << "reserve keeps what was selected";
}

TEST(SelectionBuffer, DirectWritesAndTruncation) {
  SelectionBuffer buffer;
  buffer.reserve(4);
  int* out = buffer.data();
  out[0] = 7, out[1] = 3, out[2] = 9;
  buffer.setSize(3);
  EXPECT_EQ(buffer.toVector(), (std::vector<int>{7, 3, 9}));
  buffer.truncate(5);
  EXPECT_EQ(buffer.size(), 3u);
  buffer.truncate(2);
  EXPECT_EQ(buffer.toVector(), (std::vector<int>{7, 3}));
  for (int c = 0; c < 100; ++c) buffer.push_back(c);  // beyond the reserve: grows
  EXPECT_EQ(buffer.size(), 102u);
  EXPECT_EQ(buffer[101], 99);
}

}  // namespace
}  // namespace ails::test

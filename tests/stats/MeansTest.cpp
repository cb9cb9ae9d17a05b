#include "stats/Means.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ails::test {
namespace {

using namespace stats;

TEST(StatsMeans, MeanOfNothingIsZero) {
  EXPECT_DOUBLE_EQ(mean({}), 0);
  EXPECT_DOUBLE_EQ(mean({1, 2, 6}), 3);
}

TEST(StatsMeans, GroupsKeepTheOrderTheyFirstAppearIn) {
  const auto groups = groupMeans({"b", "a", "b", "a", "b"}, {1, 10, 2, 20, 6});
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].group, "b");
  EXPECT_DOUBLE_EQ(groups[0].mean, 3);
  EXPECT_EQ(groups[0].count, 3u);
  EXPECT_EQ(groups[1].group, "a");
  EXPECT_DOUBLE_EQ(groups[1].mean, 15);
}

TEST(StatsMeans, GroupsNeedOneGroupPerValue) { EXPECT_THROW(groupMeans({"a"}, {1, 2}), std::invalid_argument); }

}  // namespace
}  // namespace ails::test

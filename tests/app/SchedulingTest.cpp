#include "app/Scheduling.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace app;

TEST(BenchScheduling, ListsTheUsableCpus) {
  const std::vector<int> cpus = usableCpus();
  ASSERT_FALSE(cpus.empty());
  for (std::size_t i = 1; i < cpus.size(); ++i) EXPECT_LT(cpus[i - 1], cpus[i]);
}

TEST(BenchScheduling, TheAutogroupPriorityComesBack) {
  const auto before = autogroupNice();
  {
    const AutogroupPriority priority;
    if (priority.error().empty()) {
      EXPECT_EQ(autogroupNice(), -20);
    }
  }
  EXPECT_EQ(autogroupNice(), before);
}

}  // namespace
}  // namespace ails::test

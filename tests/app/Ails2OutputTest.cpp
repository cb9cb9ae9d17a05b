#include "app/Ails2Output.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace ails::test {
namespace {

using namespace app;

// What `run.sh X-n101-k25.vrp 27591 5` printed (AILS-II at commit e631331, Java 17).
std::string capturedOutput() {
  std::ifstream in(AILS_TEST_DATA_DIR "/ails2-X-n101-k25.out");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(BenchAils2Output, ReadsEveryImprovementOfARealRun) {
  const auto improvements = parseAils2Output(capturedOutput());
  ASSERT_GE(improvements.size(), 5u);
  const Ails2Improvement& first = improvements.front();
  EXPECT_EQ(first.iteration, 1);
  EXPECT_EQ(first.routes, 26);
  for (std::size_t i = 1; i < improvements.size(); ++i) {
    EXPECT_LT(improvements[i].cost, improvements[i - 1].cost);
    EXPECT_GE(improvements[i].seconds, improvements[i - 1].seconds);
    EXPECT_GT(improvements[i].iteration, improvements[i - 1].iteration);
  }
  EXPECT_GE(improvements.back().cost, 27591);  // the BKS
  EXPECT_LE(improvements.back().seconds, 6.0);
}

TEST(BenchAils2Output, ReadsTheFieldsOfALine) {
  const auto improvements = parseAils2Output(
      "File: x.vrp\nlimit: 5.0\n"
      "solution quality: 28715.0 gap: 4,0738% K: 26 iteration: 3 eta: 1,0000 omega: 30,0000 time: 0.403\r\n");
  ASSERT_EQ(improvements.size(), 1u);
  EXPECT_DOUBLE_EQ(improvements[0].cost, 28715);
  EXPECT_EQ(improvements[0].routes, 26);
  EXPECT_EQ(improvements[0].iteration, 3);
  EXPECT_DOUBLE_EQ(improvements[0].seconds, 0.403);
}

TEST(BenchAils2Output, SkipsALineCutShort) {
  const auto improvements = parseAils2Output(
      "solution quality: 28715.0 gap: 4.0738% K: 26 iteration: 3 eta: 1.0000 omega: 30.0000 time: 0.403\n"
      "solution quality: 28591.0 gap: 3.6244% K: 26 itera");
  EXPECT_EQ(improvements.size(), 1u);
}

TEST(BenchAils2Output, TakesTheBestWithinTheBudget) {
  const std::vector<Ails2Improvement> improvements{{300, 3, 1, 0.2}, {200, 3, 9, 1.5}, {100, 3, 50, 2.6}};
  EXPECT_DOUBLE_EQ(bestWithinBudget(improvements, 2.5)->cost, 200);
  EXPECT_DOUBLE_EQ(bestWithinBudget(improvements, 2.6)->cost, 100);
  EXPECT_FALSE(bestWithinBudget(improvements, 0.1));
}

}  // namespace
}  // namespace ails::test

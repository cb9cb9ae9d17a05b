#include "app/BenchPlan.h"

#include "solver/InputError.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace app;

PlannedInstance x101() {
  PlannedInstance instance;
  instance.name = "X-n101-k25";
  instance.n = 101;  // as the protocols count: the name's number
  instance.customers = 100;
  return instance;
}

TEST(BenchPlanBudget, IsFactorTimesNSecondsByDefault) {
  BenchPlan plan;
  plan.factor = 0.1;
  EXPECT_EQ(plan.unit(), BudgetUnit::Seconds);
  EXPECT_DOUBLE_EQ(plan.budget(x101()), 10.1);
  EXPECT_EQ(plan.describeBudget(), "0.1 x n s");
}

TEST(BenchPlanBudget, AFixedIterationBudgetIsTheSameForEveryInstance) {
  BenchPlan plan;
  plan.iterations = 1000;
  EXPECT_EQ(plan.unit(), BudgetUnit::Iterations);
  EXPECT_DOUBLE_EQ(plan.budget(x101()), 1000);
  EXPECT_EQ(plan.describeBudget(), "1000 iterations");
  EXPECT_DOUBLE_EQ(plan.budgetSeconds(x101()), 10.1);  // still the estimate that orders runs
}

TEST(BenchPlanBudget, PerCustomerBudgetsRoundAsEvolvesDo) {
  BenchPlan plan;
  plan.iterationsPerCustomer = 10;
  EXPECT_EQ(plan.unit(), BudgetUnit::Iterations);
  EXPECT_DOUBLE_EQ(plan.budget(x101()), 1000);  // customers, not the name's 101
  EXPECT_EQ(plan.describeBudget(), "10 x n iterations (n customers)");
  plan.iterationsPerCustomer = 0.0049;
  EXPECT_DOUBLE_EQ(plan.budget(x101()), 1);  // at least one iteration
  plan.iterationsPerCustomer = 0.125;
  EXPECT_DOUBLE_EQ(plan.budget(x101()), 13);  // 12.5 rounds up, as std::llround
}

TEST(BenchPlanBudget, RefusesTwoIterationBudgets) {
  BenchSelection selection;
  selection.protocol = "Q3";
  selection.iterations = 1000;
  selection.iterationsPerCustomer = 10;
  EXPECT_THROW(planBench(selection), solver::InputError);
}

}  // namespace
}  // namespace ails::test

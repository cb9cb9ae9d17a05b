#pragma once
// A run's budget in a benchmark: seconds of wall time, or iterations of AILS.
// Iteration budgets make a comparison independent of the machine's speed and
// load; time budgets are what a user of the solver gets.

#include <optional>
#include <string>

namespace ails::app {

enum class BudgetUnit { Seconds, Iterations };

// "s" and "iterations": the CSV's budget_unit column.
const char* budgetUnitName(BudgetUnit unit);
std::optional<BudgetUnit> parseBudgetUnit(const std::string& name);
// "1.01 s", "1000 iterations".
std::string describeBudget(double value, BudgetUnit unit);

}  // namespace ails::app

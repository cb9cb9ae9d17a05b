#include "app/RunBudget.h"

#include <cstdio>

namespace ails::app {

const char* budgetUnitName(BudgetUnit unit) { return unit == BudgetUnit::Seconds ? "s" : "iterations"; }

std::optional<BudgetUnit> parseBudgetUnit(const std::string& name) {
  for (BudgetUnit unit : {BudgetUnit::Seconds, BudgetUnit::Iterations})
    if (name == budgetUnitName(unit)) return unit;
  return std::nullopt;
}

std::string describeBudget(double value, BudgetUnit unit) {
  char text[64];
  std::snprintf(text, sizeof text, "%g %s", value, budgetUnitName(unit));
  return text;
}

}  // namespace ails::app

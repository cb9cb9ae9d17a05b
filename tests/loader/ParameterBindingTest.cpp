#include "loader/ParameterBinding.h"

#include "loader/ProgramLoader.h"
#include "solver/InputError.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

const char* kProgram =
    "ruin p(step: int = 4, luck: float = 0.5, wide: int = 0) {\n"
    "  select(random_customer())\n"
    "}\n";

std::string errorOf(const std::vector<std::string>& assignments) {
  const auto program = loader::checkSource(kProgram, "p.rh");
  try {
    loader::bindParameters(program->program, assignments, "--ruin p.rh");
  } catch (const solver::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterBindingTest, DefaultsOverriddenByName) {
  const auto program = loader::checkSource(kProgram, "p.rh");
  EXPECT_EQ(loader::bindParameters(program->program, {}, "ctx"), (std::vector<double>{4, 0.5, 0}));
  EXPECT_EQ(loader::bindParameters(program->program, {"luck=0.25", "step=7"}, "ctx"),
            (std::vector<double>{7, 0.25, 0}));
}

TEST(ParameterBindingTest, ErrorsNameTheContextAndTheProblem) {
  EXPECT_NE(errorOf({"step"}).find("'step' is not name=value"), std::string::npos);
  EXPECT_NE(errorOf({"size=3"}).find("has no parameter 'size' (it has: step, luck, wide)"), std::string::npos);
  EXPECT_NE(errorOf({"luck=high"}).find("is not a number"), std::string::npos);
  EXPECT_NE(errorOf({"step=2.5"}).find("is an int"), std::string::npos);
  EXPECT_EQ(errorOf({"step=2.5"}).rfind("--ruin p.rh: ", 0), 0u);
}

}  // namespace
}  // namespace ails::test

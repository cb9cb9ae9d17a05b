#include "loader/ParameterBinding.h"

#include "loader/ProgramLoader.h"
#include "solver/InputError.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using dsl::ParamValue;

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

std::vector<ParamValue> bound(const std::vector<std::string>& assignments) {
  return loader::bindParameters(loader::checkSource(kProgram, "p.rh")->program, assignments, "ctx");
}

TEST(ParameterBindingTest, DefaultsOverriddenByName) {
  EXPECT_EQ(bound({}), (std::vector{ParamValue::ofInt(4), ParamValue::ofFloat(0.5), ParamValue::ofInt(0)}));
  EXPECT_EQ(bound({"luck=0.25", "step=7"}),
            (std::vector{ParamValue::ofInt(7), ParamValue::ofFloat(0.25), ParamValue::ofInt(0)}));
}

TEST(ParameterBindingTest, IntsAreExactOverTheWholeRange) {
  EXPECT_EQ(bound({"step=9007199254740993"})[0].asInt(), 9007199254740993);
  EXPECT_EQ(bound({"step=9223372036854775807"})[0].asInt(), INT64_MAX);
  EXPECT_EQ(bound({"step=-9223372036854775808"})[0].asInt(), INT64_MIN);
  EXPECT_EQ(bound({"luck=-1e-3", "wide=-0"})[1].asFloat(), -1e-3);
  EXPECT_EQ(bound({"luck=3"})[1].asFloat(), 3.0);
}

TEST(ParameterBindingTest, ValuesAreWrittenAsDefaultsAre) {
  for (const std::string bad : {"0x10", "inf", "nan", "-inf", "1e400", "+3", " 3", "3 ", "", "3#", "- 3", "1.", ".5"})
    EXPECT_NE(errorOf({"luck=" + bad}).find("is not a number"), std::string::npos) << bad;
  EXPECT_NE(errorOf({"step=0x10"}).find("is not a number"), std::string::npos);
  EXPECT_NE(errorOf({"step=16.0"}).find("is an int: '16.0' is not a whole number"), std::string::npos);
  EXPECT_NE(errorOf({"step=1e3"}).find("not a whole number"), std::string::npos);
  EXPECT_NE(errorOf({"step=9223372036854775808"}).find("outside the int range"), std::string::npos);
  EXPECT_NE(errorOf({"step=-9223372036854775809"}).find("is not a number"), std::string::npos);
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

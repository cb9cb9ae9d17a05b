// Parameter defaults and settings are read exactly: ints as 64-bit integers
// from the source to the running code, on both back ends.

#include "dsl/ParamLiteral.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace dsl;

std::string errorsOf(const std::string& text) {
  std::string errors;
  EXPECT_EQ(compileText(text, &errors), nullptr) << "accepted: " << text;
  return errors;
}

TEST(ParamLiteralTest, AnIntDefaultIsAWholeNumberInTheIntRange) {
  EXPECT_EQ(errorsOf("ruin a(p: int = 9223372036854775808) { }"),
            "1:17: error[E104]: the default of int parameter 'p' is outside the int range "
            "-9223372036854775808..9223372036854775807\n");
  EXPECT_EQ(
      errorsOf("ruin a(p: int = 1e300) { }"),
      "1:17: error[E104]: the default of int parameter 'p' is not a whole number; an int is written like 3 or -3\n");
  EXPECT_EQ(
      errorsOf("ruin a(q: float = 1.0, r: int = -2.5) { }"),
      "1:33: error[E104]: the default of int parameter 'r' is not a whole number; an int is written like 3 or -3\n");
  EXPECT_EQ(errorsOf("ruin a(p: int = 99999999999999999999) { }"),
            "1:17: error[E104]: integer literal does not fit in 64 bits\n");
  // In expressions the same literals are errors with their location too.
  EXPECT_EQ(errorsOf("ruin a() {\n    let y = 9223372036854775808\n}\n"),
            "2:13: error[E104]: integer literal does not fit in 64 bits\n");
  EXPECT_EQ(errorsOf("ruin a() {\n    let y = -(9223372036854775808)\n}\n"),
            "2:15: error[E104]: integer literal does not fit in 64 bits\n");
}

TEST(ParamLiteralTest, DefaultsHoldTheirExactValues) {
  const auto program = compileText(
      "ruin a(p: int = -9223372036854775808, q: int = 9007199254740993, r: float = -0.0, s: float = 3) { }");
  ASSERT_TRUE(program);
  const auto& params = program->program.params;
  EXPECT_EQ(params[0].defaultValue, ParamValue::ofInt(INT64_MIN));
  EXPECT_EQ(params[1].defaultValue, ParamValue::ofInt(9007199254740993));
  EXPECT_EQ(params[2].defaultValue, ParamValue::ofFloat(-0.0));
  EXPECT_EQ(params[3].defaultValue, ParamValue::ofFloat(3.0));
}

TEST(ParamLiteralTest, SettingsAreWrittenAsDefaultsAre) {
  std::string problem;
  EXPECT_EQ(parseParamValue("-9223372036854775808", Type::Int, problem), ParamValue::ofInt(INT64_MIN));
  EXPECT_EQ(parseParamValue("9007199254740993", Type::Float, problem), ParamValue::ofFloat(9007199254740992.0));
  EXPECT_EQ(parseParamValue("-0.0", Type::Float, problem), ParamValue::ofFloat(-0.0));
  for (const char* bad : {"0x10", "1e400", "inf", "nan", "+1", "1 ", "", "-", "1_000"}) {
    EXPECT_FALSE(parseParamValue(bad, Type::Float, problem)) << bad;
    EXPECT_EQ(problem.rfind("not a number", 0), 0u) << bad << ": " << problem;
  }
  EXPECT_FALSE(parseParamValue("2.0", Type::Int, problem));
  EXPECT_EQ(problem, "not a whole number; an int is written like 3 or -3");
  EXPECT_FALSE(parseParamValue("9223372036854775808", Type::Int, problem));
  EXPECT_EQ(problem, "outside the int range -9223372036854775808..9223372036854775807");
}

// Selects customer 2 only if p is exactly 9007199254740993, which a double
// would make ...992.
TEST(ParamLiteralTest, AnIntBeyondDoublePrecisionReachesTheProgramExactly) {
  const auto program = compileText(
      "ruin a(p: int = 9007199254740993) {\n"
      "    for c in customers() {\n"
      "        if int(c) * 1000000000000000 + 7007199254740993 == p {\n"
      "            select(c)\n"
      "        }\n"
      "    }\n"
      "}\n");
  ASSERT_TRUE(program);
  const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  std::vector<loader::Backend> backends{loader::Backend::Interpreter};
  if (loader::jitAvailable()) backends.push_back(loader::Backend::Jit);
  for (const auto backend : backends) {
    EXPECT_EQ(runOn(program, backend, state, 5, 1, 10'000).selection, std::vector<int>{2});
    const auto set = loader::bindParameters(program->program, {"p=8007199254740993"}, "test");
    EXPECT_EQ(runOn(program, backend, state, 5, 1, 10'000, set).selection, std::vector<int>{1});
    const auto off = loader::bindParameters(program->program, {"p=9007199254740992"}, "test");
    EXPECT_EQ(runOn(program, backend, state, 5, 1, 10'000, off).selection, std::vector<int>{});
  }
}

}  // namespace
}  // namespace ails::test

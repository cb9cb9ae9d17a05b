// The canonical form (`ails-dsl fmt`, the evolution's duplicate key) keeps a
// program's meaning and is a fixed point, also for literals and parameter
// defaults at the ends of their ranges.

#include "dsl/Formatter.h"
#include "dsl/Parser.h"
#include "solver/Random.h"
#include "tests/dsl/DslTestSupport.h"
#include "tests/dsl/ProgramGenerator.h"

#include <gtest/gtest.h>

#include <cctype>

namespace ails::test {
namespace {

using namespace dsl;

// What `ails-dsl fmt` prints: the canonical form of a program that parses.
std::string fmt(const std::string& text) {
  Diagnostics diagnostics;
  const auto program = parse(SourceFile("x.rh", text), diagnostics);
  EXPECT_TRUE(program) << renderBrief(SourceFile("x.rh", text), diagnostics) << text;
  return program ? format(*program) : "";
}

const char* const kInts[] = {"0", "9223372036854775807", "9007199254740993", "4611686018427387903"};
const char* const kFloats[] = {
    "1e300", "0.1", "4.9e-324", "1.7976931348623157e308", "2.5e-8", "0.30000000000000004", "9007199254740993.0"};
const char* const kIntDefaults[] = {"-9223372036854775808", "9223372036854775807", "9007199254740993", "-0"};
const char* const kFloatDefaults[] = {"-0.0", "1e-300", "1.7976931348623157e308", "9007199254740993", "-4.9e-324"};

template <std::size_t N>
std::string pick(const char* const (&options)[N], solver::Random& random) {
  return options[random.below(static_cast<int>(N))];
}

// A generated program with some of its number literals, and its parameter
// defaults, replaced by values that a double or a short printout would change.
std::string withExtremeNumbers(const std::string& text, std::uint64_t seed) {
  solver::Random random(seed);
  const std::string header = "ruin generated(p_float: float = 1.5, p_int: int = 3)";
  const std::size_t at = text.find(header);  // after the helpers
  EXPECT_NE(at, std::string::npos);
  std::string out;
  const auto isWordChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; };
  for (std::size_t i = 0; i < text.size();) {
    if (i == at) {
      out += "ruin generated(p_float: float = " + pick(kFloatDefaults, random) +
             ", p_int: int = " + pick(kIntDefaults, random) + ")";
      i += header.size();
      continue;
    }
    if (!std::isdigit(static_cast<unsigned char>(text[i])) || isWordChar(text[i - 1])) {
      out += text[i++];
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.')) ++end;
    const std::string literal = text.substr(i, end - i);
    const bool isFloat = literal.find('.') != std::string::npos;
    out += random.below(3) == 0 ? (isFloat ? pick(kFloats, random) : pick(kInts, random)) : literal;
    i = end;
  }
  return out;
}

TEST(CanonicalFormTest, FormattingKeepsWhatAProgramSelectsAndIsAFixedPoint) {
  const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  int programs = 0;
  for (std::uint64_t seed = 0; seed < 120; ++seed) {
    const std::string source = seed % 2 ? generateProgram(seed) : withExtremeNumbers(generateProgram(seed), seed);
    std::string errors;
    const auto original = compileText(source, &errors);
    ASSERT_TRUE(original) << errors << source;
    const std::string canonical = fmt(source);
    EXPECT_EQ(canonical, original->canonical);
    EXPECT_EQ(fmt(canonical), canonical) << source;
    const auto formatted = compileText(canonical, &errors);
    ASSERT_TRUE(formatted) << errors << canonical;
    ASSERT_EQ(formatted->program.params.size(), original->program.params.size());
    for (std::size_t p = 0; p < original->program.params.size(); ++p)
      EXPECT_EQ(formatted->program.params[p].defaultValue, original->program.params[p].defaultValue) << canonical;
    for (int run = 0; run < 3; ++run) {
      const int omega = 1 + static_cast<int>((seed * 7 + run * 13) % 40);
      const std::uint64_t randomSeed = seed * 10 + run;
      const RunRecord before = runOn(original, loader::Backend::Interpreter, state, omega, randomSeed, 20'000);
      const RunRecord after = runOn(formatted, loader::Backend::Interpreter, state, omega, randomSeed, 20'000);
      ASSERT_EQ(before, after) << "program " << seed << " run " << run << "\nbefore: " << describe(before)
                               << "\nafter:  " << describe(after) << "\n"
                               << source << "\n---\n"
                               << canonical;
    }
    ++programs;
  }
  EXPECT_EQ(programs, 120);
}

TEST(CanonicalFormTest, ParameterDefaultsPrintExactly) {
  EXPECT_EQ(fmt("ruin a(p: int = -9223372036854775808, q: int = 9007199254740993, r: float = -0.0) { }"),
            "ruin a(p: int = -9223372036854775808, q: int = 9007199254740993, r: float = -0.0) {\n}\n");
  EXPECT_EQ(fmt("ruin a(p: float = 9007199254740993, q: float = 1e300, r: float = 7) { }"),
            "ruin a(p: float = 9007199254740992.0, q: float = 1e+300, r: float = 7.0) {\n}\n");
}

}  // namespace
}  // namespace ails::test

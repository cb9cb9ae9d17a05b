// grammar/rh.gbnf against the parser: both accept the same programs.

#include "dsl/Formatter.h"
#include "dsl/Parser.h"
#include "tests/dsl/GbnfRecognizer.h"
#include "tests/dsl/ProgramGenerator.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ails::test {
namespace {

using namespace dsl;

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const GbnfGrammar& grammar() {
  static const GbnfGrammar g(slurp(std::string(AILS_SOURCE_DIR) + "/grammar/rh.gbnf"));
  return g;
}

bool parses(const std::string& text) {
  Diagnostics diagnostics;
  return parse(SourceFile("x.rh", text), diagnostics).has_value();
}

std::vector<std::string> validExamples() {
  std::vector<std::string> examples;
  for (const auto& dir : {"/heuristics", "/tests/dsl/golden"})
    for (const auto& entry : std::filesystem::directory_iterator(std::string(AILS_SOURCE_DIR) + dir))
      if (entry.path().extension() == ".rh") {
        std::string text = slurp(entry.path());
        if (parses(text)) examples.push_back(std::move(text));
      }
  for (std::uint64_t seed = 0; seed < 60; ++seed) examples.push_back(generateProgram(seed));
  return examples;
}

TEST(GrammarTest, GbnfAcceptsEveryProgramTheParserAccepts) {
  const auto examples = validExamples();
  ASSERT_GT(examples.size(), 70u);
  for (const auto& text : examples) {
    EXPECT_TRUE(parses(text)) << text;
    EXPECT_TRUE(grammar().accepts(text)) << text;
    // The canonical form is inside the grammar too: what fmt writes, a constrained model may write.
    Diagnostics diagnostics;
    const auto program = parse(SourceFile("x.rh", text), diagnostics);
    ASSERT_TRUE(program);
    EXPECT_TRUE(grammar().accepts(format(*program))) << format(*program);
  }
}

TEST(GrammarTest, BothEndAReturnAtItsLineEnd) {
  for (const std::string text : {
           "ruin x() {\n    return\n    select(random_customer())\n}\n",
           "ruin x() {\r    return # done\r    select(random_customer())\r}\r",
           "ruin x() {\r\n    return\r\n}\r\n",
           "ruin x() { return; select(random_customer()) }",
           "ruin x() { if true { return } }",
       }) {
    EXPECT_TRUE(parses(text)) << text;
    EXPECT_TRUE(grammar().accepts(text)) << text;
  }
  for (const std::string text : {
           "ruin x() { return select(random_customer()) }",
           "ruin x() { return if true { } }",
           "ruin x() { return -1 }",
       }) {
    EXPECT_FALSE(parses(text)) << text;
    EXPECT_FALSE(grammar().accepts(text)) << text;
  }
}

TEST(GrammarTest, BothRejectTheSameSyntaxErrors) {
  const std::vector<std::string> invalid = {
      "",
      "ruin",
      "ruin x() {",
      "ruin x() { } }",
      "ruin x() { let y = }",
      "ruin x() { let y 3 }",
      "ruin x() { if { } }",
      "ruin x() { for c customers() { } }",
      "ruin x() { for c in customers { } }",
      "ruin x() { y = }",
      "ruin x() { select(1,) }",
      "ruin x() { let y = (1 + 2 }",
      "ruin x() { let y = 1 + * 2 }",
      "ruin x() { let y = a < b < c }",
      "ruin x(a: float) { }",
      "ruin x(a: float = x) { }",
      "ruin x(a = 1.0) { }",
      "ruin x(a: int = 2.5) { }",
      "ruin x(a: int = -1e3) { }",
      "ruin x() { return 3 }",
      "ruin x() { let y = a[1][2] }",
      "ruin x() { 3 }",
      "ruin x() { else { } }",
      "ruin x() { } ruin y() { }",
  };
  for (const auto& text : invalid) {
    EXPECT_FALSE(parses(text)) << text;
    EXPECT_FALSE(grammar().accepts(text)) << text;
  }
}

// GBNF has no negation, so it cannot keep keywords out of names, nor bound an
// int default's magnitude; the parser does, with a diagnostic that says so.
// These are the known differences.
TEST(GrammarTest, KeywordsAsNamesAndIntRangesAreTheKnownDifferences) {
  for (const std::string text : {"ruin x() { let = 3 }", "ruin x(a: int = 9223372036854775808) { }"}) {
    EXPECT_FALSE(parses(text)) << text;
    EXPECT_TRUE(grammar().accepts(text)) << text;
  }
}

}  // namespace
}  // namespace ails::test

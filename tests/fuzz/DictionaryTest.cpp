// tests/fuzz/rh.dict, the fuzz targets' dictionary, is what the language
// defines: every quoted terminal of grammar/rh.ebnf (keywords, operators,
// punctuation), then every built-in function and loop source of
// dsl/Builtins.cpp's tables and `omega`, each once, in that order.

#include "dsl/Builtins.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ails::test {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The "..." terminals of a W3C EBNF text, comments (* ... *) skipped.
std::vector<std::string> quotedTerminals(const std::string& ebnf) {
  std::vector<std::string> terminals;
  for (std::size_t i = 0; i < ebnf.size(); ++i) {
    if (ebnf.compare(i, 2, "(*") == 0) {
      i = ebnf.find("*)", i + 2);
      if (i == std::string::npos) break;
      ++i;
    } else if (ebnf[i] == '"') {
      const std::size_t end = ebnf.find('"', i + 1);
      if (end == std::string::npos) break;
      terminals.push_back(ebnf.substr(i + 1, end - i - 1));
      i = end;
    }
  }
  return terminals;
}

std::string expectedDictionary() {
  std::vector<std::string> seen;
  std::string out =
      "# libFuzzer dictionary for the .rh language (tests/fuzz/README.md). Generated: tests/fuzz/DictionaryTest.cpp\n"
      "# checks that it equals grammar/rh.ebnf's terminals and dsl/Builtins.cpp's names, and prints it when not.\n";
  const auto add = [&](const std::string& token) {
    if (std::find(seen.begin(), seen.end(), token) != seen.end()) return;
    seen.push_back(token);
    out += "\"" + token + "\"\n";
  };
  out += "# keywords, operators and punctuation (grammar/rh.ebnf)\n";
  for (const auto& t : quotedTerminals(slurp(AILS_SOURCE_DIR "/grammar/rh.ebnf"))) add(t);
  out += "# built-in functions (dsl/Builtins.cpp)\n";
  for (const auto& b : dsl::builtins()) add(std::string(b.name));
  out += "# loop sources (dsl/Builtins.cpp)\n";
  for (const auto& s : dsl::loopSources()) add(std::string(s.name));
  out += "# the predeclared variable (dsl/Checker.cpp)\n";
  add("omega");
  return out;
}

TEST(DictionaryTest, QuotedTerminalsSkipComments) {
  EXPECT_EQ(quotedTerminals("(* \"no\" *) a ::= \"if\" b (* \"x\" *) \"+=\""), (std::vector<std::string>{"if", "+="}));
}

TEST(DictionaryTest, MatchesTheGrammarAndTheBuiltinTable) {
  const std::string expected = expectedDictionary();
  EXPECT_NE(expected.find("\"while\"\n"), std::string::npos);
  EXPECT_NE(expected.find("\"random_customer\"\n"), std::string::npos);
  EXPECT_NE(expected.find("\"route_customers\"\n"), std::string::npos);
  EXPECT_EQ(slurp(AILS_SOURCE_DIR "/tests/fuzz/rh.dict"), expected)
      << "tests/fuzz/rh.dict is out of date; its content should be:\n"
      << expected;
}

}  // namespace
}  // namespace ails::test

// The language reference states what the checker does: its examples check,
// its precedence examples group as written, and its claims about what is
// allowed hold.

#include "dsl/Builtins.h"
#include "dsl/Reference.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ails::test {
namespace {

std::vector<std::string> fencedPrograms(const std::string& text) {
  std::vector<std::string> programs;
  const std::string open = "```rh\n", close = "```";
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at)) {
    at += open.size();
    const std::size_t end = text.find(close, at);
    programs.push_back(text.substr(at, end - at));
    at = end;
  }
  return programs;
}

// The canonical text of `let v = EXPR` among the precedence examples' variables.
std::string canonicalExpression(const std::string& expression) {
  const std::string text =
      "ruin p() {\n    let a = true; let b = false; let c = true\n"
      "    let x = 1; let y = 2; let z = 3\n    let v = " +
      expression + "\n}\n";
  std::string errors;
  const auto program = compileText(text, &errors);
  EXPECT_TRUE(program) << expression << ": " << errors;
  return program ? program->canonical : errors;
}

TEST(Reference, EveryExampleProgramChecks) {
  const auto programs = fencedPrograms(dsl::languageReference());
  EXPECT_GE(programs.size(), 2u);
  for (const auto& text : programs) {
    std::string errors;
    EXPECT_TRUE(compileText(text, &errors)) << text << errors;
  }
}

TEST(Reference, EachPrecedenceExampleGroupsAsItSays) {
  for (const auto& e : dsl::precedenceExamples())
    EXPECT_EQ(canonicalExpression(e.written), canonicalExpression(e.means)) << e.written << " vs " << e.means;
}

TEST(Reference, APrecedenceExampleWouldSeeAWrongGrouping) {
  EXPECT_NE(canonicalExpression("not a == b and c"), canonicalExpression("not (a == b and c)"));
  EXPECT_NE(canonicalExpression("a or b and c"), canonicalExpression("(a or b) and c"));
}

TEST(Reference, WhatItSaysIsAllowedChecks) {
  const char* allowed[] = {
      // one-line blocks, ';' between statements, compound assignment of an element
      "ruin p() {\n    let i = 0; let j = 1\n    for c in customers() { if selected(c) { continue } }\n}\n",
      "ruin p() {\n    let a = array(0.0)\n    a[1] += 2.5\n    a[1] *= 2\n}\n",
      // customers and routes compare with == and !=
      "ruin p() {\n    let c = random_customer()\n    if c == depot() or route_of(c) != route(0) { return }\n}\n",
      // an inner block may declare a name again
      "ruin p() {\n    let x = 1\n    if true { let x = 2.5 }\n}\n",
      // a helper assigns its scalar copy and writes the caller's array; an int for a float
      "fn f(c: customer, a: array(int), w: float) {\n    c = next(c)\n    a[c] = 1\n}\n"
      "ruin p() {\n    let a = array(0)\n    f(random_customer(), a, 2)\n}\n",
      // an if with an else whose branches return, as the last statement
      "fn g(x: int) -> int {\n    if x > 0 { return 1 } else { return 2 }\n}\nruin p() {\n    let y = g(3)\n}\n",
  };
  for (const char* text : allowed) {
    std::string errors;
    EXPECT_TRUE(compileText(text, &errors)) << text << errors;
  }
}

TEST(Reference, WhatItSaysIsAnErrorIsOne) {
  const std::pair<const char*, const char*> refused[] = {
      {"ruin p() {\n    let x = 1 < 2 < 3\n}\n", "comparisons do not chain"},
      {"ruin p(k: int = 1) {\n    k = 2\n}\n", "E305"},
      {"ruin p() {\n    omega = 2\n}\n", "E305"},
      {"ruin p() {\n    for c in customers() { c = depot() }\n}\n", "E305"},
      {"ruin p() {\n    let x = 1\n    let x = 2\n}\n", "E308"},
      // a loop never counts as returning, not even `while true`
      {"fn f() -> int {\n    while true { return 1 }\n}\nruin p() {\n    let y = f()\n}\n", "E311"},
      // a helper does not see the heuristic's parameters
      {"fn f() -> int {\n    return k\n}\nruin p(k: int = 1) {\n    let y = f()\n}\n", "E301"},
      // a helper calls only those above it
      {"fn f() {\n    g()\n}\nfn g() {\n    select(random_customer())\n}\nruin p() {\n    f()\n}\n", "E312"},
      // arrays are declared in the ruin block only
      {"fn f() {\n    let a = array(0)\n}\nruin p() {\n    f()\n}\n", "E401"},
      // a helper is not named like a built-in
      {"fn dist() {\n    return\n}\nruin p() {\n    dist()\n}\n", "E308"},
  };
  for (const auto& [text, code] : refused) {
    std::string errors;
    EXPECT_FALSE(compileText(text, &errors)) << text;
    EXPECT_NE(errors.find(code), std::string::npos) << text << errors;
  }
}

TEST(Reference, ListsEveryBuiltinAndLoopSource) {
  const std::string reference = dsl::languageReference();
  for (const auto& b : dsl::builtins()) EXPECT_NE(reference.find(std::string(b.signature)), std::string::npos);
  for (const auto& l : dsl::loopSources()) EXPECT_NE(reference.find(std::string(l.signature)), std::string::npos);
}

}  // namespace
}  // namespace ails::test

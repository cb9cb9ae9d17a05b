// The parser against grammar/rh.ebnf where it is easy to get wrong: what ends
// a `return`, and nesting limits counted in the units their messages name.

#include "dsl/Parser.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace dsl;

std::string errorsOf(const std::string& text) {
  std::string errors;
  EXPECT_EQ(compileText(text, &errors), nullptr) << "accepted: " << text.substr(0, 300);
  return errors;
}

std::shared_ptr<const CheckedProgram> accepted(const std::string& text) {
  std::string errors;
  auto program = compileText(text, &errors);
  EXPECT_TRUE(program) << errors << text.substr(0, 300);
  return program;
}

TEST(ParserTest, ALineEndEndsReturn) {
  const auto program = accepted(
      "ruin x() {\n    let c = random_customer()\n    if false {\n        return\n    }\n    return\n    "
      "select(c)\n}\n");
  ASSERT_TRUE(program);
  ASSERT_EQ(program->program.body.size(), 4u);
  EXPECT_EQ(program->program.body[2]->kind, Stmt::Kind::Return);
  EXPECT_EQ(program->program.body[3]->kind, Stmt::Kind::Call);
  accepted("ruin x() {\n    return # done\n    select(random_customer())\n}\n");
  accepted("ruin x() { return; select(random_customer()) }");
  accepted("ruin x() { if true { return } }");
  EXPECT_EQ(errorsOf("ruin x() {\n    return select(random_customer())\n}\n"),
            "2:12: error[E201]: 'return' takes no value: the selection is the result\n");
  EXPECT_EQ(errorsOf("ruin x() { return 3 }"),
            "1:19: error[E201]: 'return' takes no value: the selection is the result\n");
  EXPECT_EQ(errorsOf("ruin x() { return if true { } }"),
            "1:19: error[E201]: 'return' takes no value: the selection is the result\n");
}

std::string nestedIfs(int n) {
  std::string s = "ruin x() {\n";
  for (int i = 0; i < n; ++i) s += "if true {\n";
  s += "select(random_customer())\n";
  for (int i = 0; i < n; ++i) s += "}\n";
  return s + "}\n";
}

TEST(ParserTest, BlockNestingIsCountedInBlocks) {
  accepted(nestedIfs(kMaxBlockDepth));
  EXPECT_EQ(errorsOf(nestedIfs(kMaxBlockDepth + 1)),
            "66:9: error[E202]: nested too deeply (the limit is 64 blocks inside one another)\n");
  std::string loops = "ruin x() {\n";
  for (int i = 0; i < kMaxBlockDepth; ++i) loops += "for c" + std::to_string(i) + " in customers() {\n";
  accepted(loops + std::string(kMaxBlockDepth, '}') + "}");
}

std::string elseIfChain(int branches, int nestedIn = 0) {
  std::string s = "ruin x() {\nlet c = random_customer()\n";
  for (int i = 0; i < nestedIn; ++i) s += "if true {\n";
  s += "if int(c) == 0 {\n    select(c)\n}";
  for (int i = 1; i < branches; ++i) s += " else if int(c) == " + std::to_string(i) + " {\n    select(c)\n}";
  s += " else {\n    select(c)\n}\n";
  for (int i = 0; i < nestedIn; ++i) s += "}\n";
  return s + "}\n";
}

TEST(ParserTest, AnElseIfChainIsNotNesting) {
  accepted(elseIfChain(70));
  accepted(elseIfChain(500));
  accepted(elseIfChain(100, kMaxBlockDepth - 1));
  // Deep inside blocks, a long chain's canonical form (indented) outgrows the
  // size limit: refused, so that whatever checks still checks once formatted.
  EXPECT_NE(errorsOf(elseIfChain(500, kMaxBlockDepth - 1)).find("error[E101]: formatted, the heuristic is"),
            std::string::npos);
  accepted(elseIfChain(kMaxStatementDepth));
  const std::string errors = errorsOf(elseIfChain(kMaxStatementDepth + 1));
  EXPECT_NE(errors.find("error[E202]: nested too deeply (the limit is 1000 'else if' branches and blocks around a "
                        "statement)"),
            std::string::npos)
      << errors;
  // The blocks around a chain count towards the same limit.
  EXPECT_NE(errorsOf(elseIfChain(kMaxStatementDepth - 9, 10)).find("'else if' branches and blocks"), std::string::npos);
  accepted(elseIfChain(kMaxStatementDepth - 10, 10));
}

// `else { if ... }` is the tree of `else if` and formats as one: a block
// there counts as much as an `else if` towards the statement depth, so the
// canonical form is within the limits whenever the original is.
TEST(ParserTest, AnElseBlockHoldingOnlyAnIfIsWithinTheLimitsAsAnElseIf) {
  std::string s = "ruin x() {\nlet c = random_customer()\nif int(c) == 0 { select(c) }";
  for (int i = 1; i < 900; ++i) s += " else if int(c) == " + std::to_string(i) + " { select(c) }";
  for (int i = 0; i < 60; ++i) s += " else { if int(c) == -" + std::to_string(i) + " { select(c) }";
  s += std::string(60, '}') + "\n}\n";
  const auto program = accepted(s);
  ASSERT_TRUE(program);
  EXPECT_EQ(program->canonical.find("else {"), std::string::npos);
  const auto formatted = accepted(program->canonical);
  ASSERT_TRUE(formatted);
  EXPECT_EQ(formatted->canonical, program->canonical);
}

TEST(ParserTest, ExpressionLimitsAreCountedInTheirUnits) {
  const auto parens = [](int n) {
    return "ruin x() { let y = " + std::string(n, '(') + "1" + std::string(n, ')') + " }";
  };
  accepted(parens(kMaxBracketDepth));
  EXPECT_NE(
      errorsOf(parens(kMaxBracketDepth + 1))
          .find("nested too deeply (the limit is 64 parentheses, brackets and argument lists inside one another)"),
      std::string::npos);
  const auto calls = [](int n) {
    std::string s = "ruin x() { let y = ";
    for (int i = 0; i < n; ++i) s += "abs(";
    return s + "1" + std::string(n, ')') + " }";
  };
  accepted(calls(kMaxBracketDepth));
  EXPECT_NE(errorsOf(calls(kMaxBracketDepth + 1)).find("64 parentheses"), std::string::npos);
  const auto sum = [](int operations) {
    std::string s = "ruin x() { let y = 1";
    for (int i = 0; i < operations; ++i) s += " + 1";
    return s + " }";
  };
  accepted(sum(kMaxExpressionHeight - 1));
  EXPECT_NE(errorsOf(sum(kMaxExpressionHeight)).find("the limit is 256 operations inside one another"),
            std::string::npos);
  accepted("ruin x() { let y = " + std::string(kMaxExpressionHeight - 1, '-') + "1 }");
  EXPECT_NE(errorsOf("ruin x() { let y = " + std::string(kMaxExpressionHeight + 1, '-') + "x }").find("256 operations"),
            std::string::npos);
}

}  // namespace
}  // namespace ails::test

// LF, CR LF and a lone CR each end a line: in the lexer (comments, the end of
// a `return`), in line and column numbers and in the quoted source line.

#include "dsl/Source.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace dsl;

std::string withLineEnds(std::string text, const std::string& lineEnd) {
  for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + lineEnd.size()))
    text.replace(at, 1, lineEnd);
  return text;
}

const char* const kProgram =
    "# a comment on the first line\n"
    "ruin x() {\n"
    "    let c = random_customer() // a comment\n"
    "    return\n"
    "    select(c)\n"
    "    y = 1\n"
    "}\n";

TEST(LineEndTest, EveryKindEndsALineAndAComment) {
  for (const std::string lineEnd : {"\n", "\r\n", "\r"}) {
    const std::string text = withLineEnds(kProgram, lineEnd);
    std::string errors;
    EXPECT_EQ(compileText(text, &errors), nullptr);
    // The comments end at their line ends, `return` ends at its own, and the
    // one error is where an editor shows it.
    EXPECT_EQ(errors, "6:5: error[E301]: unknown variable 'y'; declare it first with 'let y = ...'\n")
        << "line end "
        << (lineEnd == "\r"   ? "CR"
            : lineEnd == "\n" ? "LF"
                              : "CR LF");
    const SourceFile file("x.rh", text);
    EXPECT_EQ(file.line(6), "    y = 1");
    EXPECT_EQ(file.line(1), "# a comment on the first line");
    EXPECT_EQ(file.locate(static_cast<std::uint32_t>(text.find('y'))).line, 6);
  }
}

TEST(LineEndTest, TheQuotedLineHasNoLineEndInIt) {
  const SourceFile file("x.rh", "ruin x() {\r    y = 1\r}\r");
  Diagnostics diagnostics;
  diagnostics.error("E301", {15, 16}, "unknown variable 'y'");
  EXPECT_EQ(renderText(file, diagnostics), "x.rh:2:5: error[E301]: unknown variable 'y'\n      y = 1\n      ^\n");
}

TEST(LineEndTest, MixedLineEndsCountOneLineEach) {
  const SourceFile file("x.rh", "a\r\nb\rc\nd\n\re");
  EXPECT_EQ(file.locate(3).line, 2);   // b
  EXPECT_EQ(file.locate(5).line, 3);   // c
  EXPECT_EQ(file.locate(7).line, 4);   // d
  EXPECT_EQ(file.locate(10).line, 6);  // e, after an empty line 5
  EXPECT_EQ(file.line(1), "a");
  EXPECT_EQ(file.line(5), "");
  EXPECT_EQ(file.line(6), "e");
}

}  // namespace
}  // namespace ails::test

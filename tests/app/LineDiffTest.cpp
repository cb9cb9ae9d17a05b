// The line diff of a candidate against its parent: minimal, in order, and
// grouped into hunks with context as `diff -u` would.

#include "app/LineDiff.h"

#include <gtest/gtest.h>

#include <string>

namespace ails::test {
namespace {

using app::DiffLine;

// The diff as "-x", "+y", " z" lines joined by '|'.
std::string render(const std::vector<DiffLine>& diff) {
  std::string out;
  for (const auto& line : diff) {
    if (!out.empty()) out += '|';
    out += line.kind == DiffLine::Kind::Added ? '+' : line.kind == DiffLine::Kind::Removed ? '-' : ' ';
    out += line.text;
  }
  return out;
}

TEST(LineDiff, KeepsTheLongestCommonSubsequence) {
  EXPECT_EQ(render(app::diffLines("a\nb\nc\nd\n", "a\nc\nx\nd\n")), " a|-b| c|+x| d");
  // "b c" is longer than "a", so it is kept although "a" comes first.
  EXPECT_EQ(render(app::diffLines("a\nb\nc", "b\nc\na")), "-a| b| c|+a");
  EXPECT_EQ(render(app::diffLines("x\ny", "p\nq")), "-x|-y|+p|+q");
}

TEST(LineDiff, EmptyTextsAndSameTexts) {
  EXPECT_EQ(render(app::diffLines("", "")), "");
  EXPECT_EQ(render(app::diffLines("", "a\nb")), "+a|+b");
  EXPECT_EQ(render(app::diffLines("a\nb\n", "")), "-a|-b");
  EXPECT_EQ(render(app::diffLines("a\n\nb", "a\n\nb")), " a| | b");
  EXPECT_TRUE(app::diffHunks(app::diffLines("a\nb", "a\nb"), 3).empty());
}

TEST(LineDiff, OverTheCellLimitTheMiddleIsReplacedWhole) {
  // The common first and last lines are kept; the middle (2 x 2 lines) exceeds 3 cells.
  EXPECT_EQ(render(app::diffLines("s\na\nb\ne", "s\nb\nc\ne", 3)), " s|-a|-b|+b|+c| e");
  EXPECT_EQ(render(app::diffLines("s\na\nb\ne", "s\nb\nc\ne", 4)), " s|-a| b|+c| e");
}

TEST(LineDiff, HunksCarryContextAndLineNumbers) {
  std::string before, after;
  for (int i = 1; i <= 20; ++i) {
    before += std::to_string(i) + "\n";
    after += (i == 5 ? std::string("five") : i == 16 ? std::string("sixteen") : std::to_string(i)) + "\n";
  }
  const auto hunks = app::diffHunks(app::diffLines(before, after), 2);
  ASSERT_EQ(hunks.size(), 2u);
  EXPECT_EQ(hunks[0].beforeStart, 3);
  EXPECT_EQ(hunks[0].beforeCount, 5);
  EXPECT_EQ(hunks[0].afterStart, 3);
  EXPECT_EQ(hunks[0].afterCount, 5);
  EXPECT_EQ(render(hunks[0].lines), " 3| 4|-5|+five| 6| 7");
  EXPECT_EQ(hunks[1].beforeStart, 14);
  EXPECT_EQ(render(hunks[1].lines), " 14| 15|-16|+sixteen| 17| 18");
  // With more context the two changes share one hunk.
  EXPECT_EQ(app::diffHunks(app::diffLines(before, after), 5).size(), 1u);
}

TEST(LineDiff, AnAddedLineCountsOnlyOnTheAfterSide) {
  const auto hunks = app::diffHunks(app::diffLines("a\nb\nc", "a\nb\nnew\nc"), 1);
  ASSERT_EQ(hunks.size(), 1u);
  EXPECT_EQ(hunks[0].beforeStart, 2);
  EXPECT_EQ(hunks[0].beforeCount, 2);
  EXPECT_EQ(hunks[0].afterCount, 3);
}

}  // namespace
}  // namespace ails::test

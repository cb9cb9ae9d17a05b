#pragma once
// A line diff (longest common subsequence) of two texts, and its hunks with
// context lines, as the HTML evolution report shows a candidate against its
// parents.

#include <string>
#include <string_view>
#include <vector>

namespace ails::app {

struct DiffLine {
  enum class Kind { Same, Removed, Added };
  Kind kind;
  std::string text;
};

// Every line of `before` and `after` in order: the kept ones once, the others
// removed or added. Minimal when the differing middle (after the common first
// and last lines) has at most `maxCells` line pairs; otherwise that middle is
// all removed then all added, so that a huge text cannot take quadratic time.
std::vector<DiffLine> diffLines(std::string_view before, std::string_view after, long long maxCells = 4'000'000);

struct DiffHunk {
  int beforeStart = 0, beforeCount = 0;  // 1-based first line, as `diff -u` numbers them
  int afterStart = 0, afterCount = 0;
  std::vector<DiffLine> lines;
};

// The changed lines, each with up to `context` kept lines around it; close
// changes share a hunk. Empty when the texts have the same lines.
std::vector<DiffHunk> diffHunks(const std::vector<DiffLine>& diff, int context);

}  // namespace ails::app

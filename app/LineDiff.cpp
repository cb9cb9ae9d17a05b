#include "app/LineDiff.h"

#include <algorithm>
#include <cstdint>

namespace ails::app {
namespace {

std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const auto end = text.find('\n');
    if (end == std::string_view::npos) {
      lines.push_back(text);
      break;
    }
    lines.push_back(text.substr(0, end));
    text.remove_prefix(end + 1);
  }
  return lines;
}

using Lines = std::vector<std::string_view>;

// The LCS of a[0..n) and b[0..m) by dynamic programming from the ends, then
// walked forwards; removals before additions where both are possible.
void diffMiddle(const Lines& a, std::size_t a0, std::size_t n, const Lines& b, std::size_t b0, std::size_t m,
                std::vector<DiffLine>& out) {
  std::vector<std::uint32_t> lcs((n + 1) * (m + 1), 0);
  auto at = [&](std::size_t i, std::size_t j) -> std::uint32_t& { return lcs[i * (m + 1) + j]; };
  for (std::size_t i = n; i-- > 0;)
    for (std::size_t j = m; j-- > 0;)
      at(i, j) = a[a0 + i] == b[b0 + j] ? at(i + 1, j + 1) + 1 : std::max(at(i + 1, j), at(i, j + 1));
  std::size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && a[a0 + i] == b[b0 + j]) {
      out.push_back({DiffLine::Kind::Same, std::string(a[a0 + i])});
      ++i, ++j;
    } else if (i < n && (j == m || at(i + 1, j) >= at(i, j + 1))) {
      out.push_back({DiffLine::Kind::Removed, std::string(a[a0 + i++])});
    } else {
      out.push_back({DiffLine::Kind::Added, std::string(b[b0 + j++])});
    }
  }
}

}  // namespace

std::vector<DiffLine> diffLines(std::string_view before, std::string_view after, long long maxCells) {
  const Lines a = splitLines(before), b = splitLines(after);
  std::size_t prefix = 0;
  while (prefix < a.size() && prefix < b.size() && a[prefix] == b[prefix]) ++prefix;
  std::size_t suffix = 0;
  while (suffix < a.size() - prefix && suffix < b.size() - prefix &&
         a[a.size() - 1 - suffix] == b[b.size() - 1 - suffix])
    ++suffix;
  const std::size_t n = a.size() - prefix - suffix, m = b.size() - prefix - suffix;

  std::vector<DiffLine> out;
  for (std::size_t i = 0; i < prefix; ++i) out.push_back({DiffLine::Kind::Same, std::string(a[i])});
  if (static_cast<double>(n) * static_cast<double>(m) <= static_cast<double>(maxCells)) {
    diffMiddle(a, prefix, n, b, prefix, m, out);
  } else {
    for (std::size_t i = 0; i < n; ++i) out.push_back({DiffLine::Kind::Removed, std::string(a[prefix + i])});
    for (std::size_t j = 0; j < m; ++j) out.push_back({DiffLine::Kind::Added, std::string(b[prefix + j])});
  }
  for (std::size_t i = a.size() - suffix; i < a.size(); ++i) out.push_back({DiffLine::Kind::Same, std::string(a[i])});
  return out;
}

std::vector<DiffHunk> diffHunks(const std::vector<DiffLine>& diff, int context) {
  const int size = static_cast<int>(diff.size());
  // Whether each line is within `context` lines of a change.
  std::vector<bool> shown(diff.size(), false);
  for (int k = 0; k < size; ++k) {
    if (diff[k].kind == DiffLine::Kind::Same) continue;
    for (int c = std::max(0, k - context); c <= std::min(size - 1, k + context); ++c) shown[c] = true;
  }
  std::vector<DiffHunk> hunks;
  int beforeLine = 1, afterLine = 1;
  bool open = false;
  for (int k = 0; k < size; ++k) {
    const auto& line = diff[k];
    if (shown[k]) {
      if (!open) hunks.push_back({beforeLine, 0, afterLine, 0, {}});
      open = true;
      DiffHunk& hunk = hunks.back();
      hunk.lines.push_back(line);
      hunk.beforeCount += line.kind != DiffLine::Kind::Added;
      hunk.afterCount += line.kind != DiffLine::Kind::Removed;
    } else {
      open = false;
    }
    beforeLine += line.kind != DiffLine::Kind::Added;
    afterLine += line.kind != DiffLine::Kind::Removed;
  }
  return hunks;
}

}  // namespace ails::app

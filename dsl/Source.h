#pragma once
// A source file held in memory, and byte ranges into it with line/column lookup.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ails::dsl {

struct SourceRange {
  std::uint32_t begin = 0;  // byte offsets, end exclusive
  std::uint32_t end = 0;
};

struct LineColumn {
  int line;    // 1-based
  int column;  // 1-based, in bytes
};

class SourceFile {
 public:
  SourceFile(std::string name, std::string text);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  LineColumn locate(std::uint32_t offset) const;
  // The text of a 1-based line, without its line break.
  std::string_view line(int line) const;

 private:
  std::string name_;
  std::string text_;
  std::vector<std::uint32_t> lineStarts_;
};

}  // namespace ails::dsl

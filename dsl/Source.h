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
  // `text` is the beginning of a file of `size` bytes (a reader stops one
  // byte past the size limit, whose message gives `size`); never less than
  // the text's own size.
  SourceFile(std::string name, std::string text, std::uint64_t size);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  std::uint64_t size() const { return size_; }  // of the whole file
  LineColumn locate(std::uint32_t offset) const;
  // The text of a 1-based line, without its line break.
  std::string_view line(int line) const;

 private:
  std::string name_;
  std::string text_;
  std::uint64_t size_;
  std::vector<std::uint32_t> lineStarts_;
};

}  // namespace ails::dsl

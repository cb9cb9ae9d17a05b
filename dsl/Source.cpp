#include "dsl/Source.h"

#include <algorithm>

namespace ails::dsl {

SourceFile::SourceFile(std::string name, std::string text) : SourceFile(std::move(name), std::move(text), 0) {}

SourceFile::SourceFile(std::string name, std::string text, std::uint64_t size)
    : name_(std::move(name)), text_(std::move(text)), size_(std::max<std::uint64_t>(size, text_.size())) {
  lineStarts_.push_back(0);
  // LF, CR LF and a lone CR each end a line, as in the lexer.
  for (std::uint32_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\r' && i + 1 < text_.size() && text_[i + 1] == '\n') ++i;
    if (text_[i] == '\n' || text_[i] == '\r') lineStarts_.push_back(i + 1);
  }
}

LineColumn SourceFile::locate(std::uint32_t offset) const {
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
  const auto after = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
  const auto line = static_cast<int>(after - lineStarts_.begin());
  return {line, static_cast<int>(offset - lineStarts_[line - 1]) + 1};
}

std::string_view SourceFile::line(int line) const {
  if (line < 1 || line > static_cast<int>(lineStarts_.size())) return {};
  const std::uint32_t begin = lineStarts_[line - 1];
  std::uint32_t end =
      line < static_cast<int>(lineStarts_.size()) ? lineStarts_[line] : static_cast<std::uint32_t>(text_.size());
  if (end > begin && text_[end - 1] == '\n') --end;
  if (end > begin && text_[end - 1] == '\r') --end;
  return std::string_view(text_).substr(begin, end - begin);
}

}  // namespace ails::dsl

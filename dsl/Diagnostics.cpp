#include "dsl/Diagnostics.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace ails::dsl {

void Diagnostics::error(std::string code, SourceRange range, std::string message) {
  // Nested constructs that fail at one place (an unclosed '{' in an unclosed '{') say it once.
  if (count_ > 0 && lastRange_.begin == range.begin && lastMessage_ == message) return;
  ++count_;
  lastRange_ = range;
  lastMessage_ = message;
  if (list_.size() < kMaxKeptDiagnostics) list_.push_back({std::move(code), std::move(message), range});
}

namespace {

// Bytes that are not printable ASCII are shown as '?' so that a hostile file
// cannot put control sequences on the user's terminal.
std::string printable(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c != '\t' && (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)) c = '?';
  return out;
}

std::string notShown(std::size_t count) {
  return std::to_string(count) + " more error" + (count == 1 ? "" : "s") + " not shown";
}

nlohmann::json jsonList(const SourceFile& file, const std::vector<Diagnostic>& diagnostics) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& d : diagnostics) {
    const LineColumn begin = file.locate(d.range.begin);
    const LineColumn end = file.locate(d.range.end);
    list.push_back({{"file", file.name()},
                    {"line", begin.line},
                    {"column", begin.column},
                    {"end_line", end.line},
                    {"end_column", end.column},
                    {"code", d.code},
                    {"severity", "error"},
                    {"message", d.message}});
  }
  return list;
}

std::string dump(const nlohmann::json& list) {
  return list.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace

std::string renderText(const SourceFile& file, const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) {
    const LineColumn at = file.locate(d.range.begin);
    out += file.name() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": error[" + d.code +
           "]: " + d.message + "\n";
    const std::string line = printable(file.line(at.line).substr(0, 300));
    out += "  " + line + "\n  ";
    const LineColumn last = file.locate(std::max(d.range.begin, d.range.end > 0 ? d.range.end - 1 : 0));
    const int width = last.line == at.line ? std::max(1, last.column - at.column + 1) : 1;
    const int start = std::min<int>(at.column - 1, static_cast<int>(line.size()));
    for (int i = 0; i < start; ++i) out += line[i] == '\t' ? '\t' : ' ';
    out += '^';
    out += std::string(std::min(width, 300) - 1, '~');
    out += '\n';
  }
  return out;
}

std::string renderText(const SourceFile& file, const Diagnostics& diagnostics) {
  std::string out = renderText(file, diagnostics.list());
  if (diagnostics.notKept() > 0) out += file.name() + ": " + notShown(diagnostics.notKept()) + "\n";
  return out;
}

std::string renderJson(const SourceFile& file, const std::vector<Diagnostic>& diagnostics) {
  return dump(jsonList(file, diagnostics));
}

std::string renderJson(const SourceFile& file, const Diagnostics& diagnostics) {
  nlohmann::json list = jsonList(file, diagnostics.list());
  if (diagnostics.notKept() > 0)
    list.push_back({{"file", file.name()},
                    {"severity", "note"},
                    {"message", notShown(diagnostics.notKept())},
                    {"count", diagnostics.notKept()}});
  return dump(list);
}

std::string renderBrief(const SourceFile& file, const Diagnostics& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics.list()) {
    const LineColumn at = file.locate(d.range.begin);
    out += std::to_string(at.line) + ":" + std::to_string(at.column) + ": error[" + d.code + "]: " + d.message + "\n";
  }
  if (diagnostics.notKept() > 0) out += notShown(diagnostics.notKept()) + "\n";
  return out;
}

}  // namespace ails::dsl

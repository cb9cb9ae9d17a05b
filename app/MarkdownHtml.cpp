#include "app/MarkdownHtml.h"

#include "app/HtmlEscape.h"

#include <sstream>
#include <vector>

namespace ails::app {
namespace {

// Escaped text with `code` spans; an unmatched backtick stays as it is.
std::string inlineHtml(std::string_view text) {
  std::string out;
  while (!text.empty()) {
    const auto open = text.find('`');
    const auto close = open == std::string_view::npos ? open : text.find('`', open + 1);
    if (close == std::string_view::npos) {
      out += escapeHtml(text);
      break;
    }
    out +=
        escapeHtml(text.substr(0, open)) + "<code>" + escapeHtml(text.substr(open + 1, close - open - 1)) + "</code>";
    text.remove_prefix(close + 1);
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> cells(std::string_view row) {
  row = trim(row);
  if (!row.empty() && row.front() == '|') row.remove_prefix(1);
  if (!row.empty() && row.back() == '|') row.remove_suffix(1);
  std::vector<std::string_view> out;
  for (;;) {
    const auto bar = row.find('|');
    out.push_back(trim(row.substr(0, bar)));
    if (bar == std::string_view::npos) return out;
    row.remove_prefix(bar + 1);
  }
}

bool isAlignmentRow(std::string_view row) {
  if (row.find("---") == std::string_view::npos) return false;
  for (char c : row)
    if (c != '|' && c != '-' && c != ':' && c != ' ') return false;
  return true;
}

class Converter {
 public:
  std::string run(std::string_view markdown) {
    std::vector<std::string_view> lines;
    while (!markdown.empty()) {
      const auto end = markdown.find('\n');
      lines.push_back(markdown.substr(0, end));
      if (end == std::string_view::npos) break;
      markdown.remove_prefix(end + 1);
    }
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string_view line = lines[i];
      if (line.rfind('|', 0) == 0) {
        // A table: its header row, when the alignment row follows it.
        const bool header = i + 1 < lines.size() && isAlignmentRow(lines[i + 1]);
        if (header) {
          close();
          alignRight_.clear();
          for (auto c : cells(lines[i + 1])) alignRight_.push_back(!c.empty() && c.back() == ':');
          out_ << "<table><thead>" << row(line, "th") << "</thead><tbody>\n";
          block_ = "</tbody></table>\n";
          ++i;
        } else {
          if (block_.rfind("</tbody>", 0) != 0) open("<table><tbody>\n", "</tbody></table>\n");
          out_ << row(line, "td");
        }
      } else if (line.rfind("## ", 0) == 0 || line.rfind("### ", 0) == 0) {
        close();
        const char* tag = line[2] == '#' ? "h4" : "h3";
        out_ << '<' << tag << '>' << inlineHtml(line.substr(line.find(' ') + 1)) << "</" << tag << ">\n";
      } else if (line.rfind("- ", 0) == 0) {
        if (block_ != "</ul>\n") open("<ul>\n", "</ul>\n");
        out_ << "<li>" << inlineHtml(line.substr(2)) << "</li>\n";
      } else if (trim(line).empty()) {
        close();
      } else {
        if (block_ == "</p>\n")
          out_ << "<br>\n";
        else
          open("<p>", "</p>\n");
        out_ << inlineHtml(line);
      }
    }
    close();
    return out_.str();
  }

 private:
  std::string row(std::string_view line, const char* tag) const {
    std::string out = "<tr>";
    const auto parts = cells(line);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const bool right = k < alignRight_.size() && alignRight_[k];
      out += std::string("<") + tag + (right ? " class=\"num\">" : ">") + inlineHtml(parts[k]) + "</" + tag + ">";
    }
    return out + "</tr>\n";
  }
  void open(const char* start, const char* end) {
    close();
    out_ << start;
    block_ = end;
  }
  void close() {
    out_ << block_;
    block_.clear();
  }

  std::ostringstream out_;
  std::string block_;  // what closes the open block
  std::vector<bool> alignRight_;
};

}  // namespace

std::string markdownToHtml(std::string_view markdown) { return Converter().run(markdown); }

}  // namespace ails::app

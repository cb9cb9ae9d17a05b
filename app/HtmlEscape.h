#pragma once
// Text made safe for HTML and SVG, in element content and in quoted
// attribute values alike: the archive's text is untrusted (LLM answers).

#include <string>
#include <string_view>

namespace ails::app {

inline std::string escapeHtml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      case '\0': out += "&#65533;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace ails::app

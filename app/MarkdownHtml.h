#pragma once
// The text report's markdown as HTML: the subset `ails evolve report` prints
// (## headings, pipe tables with their alignment row, "- " lists, `code`,
// paragraphs). Every character of the text is escaped.

#include <string>
#include <string_view>

namespace ails::app {

std::string markdownToHtml(std::string_view markdown);

}  // namespace ails::app

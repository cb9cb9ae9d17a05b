// The text report's markdown as HTML, escaped.

#include "app/MarkdownHtml.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

TEST(MarkdownHtml, TablesHeadingsListsAndParagraphs) {
  const std::string html = app::markdownToHtml(
      "3 candidates\nbest: #2\n\n## Operators\n\n| operator | candidates |\n|---|---:|\n| O1 | 4 |\n\n- rule: `x < "
      "y`\n");
  EXPECT_EQ(html,
            "<p>3 candidates<br>\nbest: #2</p>\n<h3>Operators</h3>\n"
            "<table><thead><tr><th>operator</th><th class=\"num\">candidates</th></tr>\n</thead><tbody>\n"
            "<tr><td>O1</td><td class=\"num\">4</td></tr>\n</tbody></table>\n"
            "<ul>\n<li>rule: <code>x &lt; y</code></li>\n</ul>\n");
}

TEST(MarkdownHtml, EscapesEverything) {
  const std::string html = app::markdownToHtml("## <script>\n| a<b> | \"q\" & 'r' |\n`</code><img>` and ` alone\n");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_NE(html.find("<h3>&lt;script&gt;</h3>"), std::string::npos);
  EXPECT_NE(html.find("<td>a&lt;b&gt;</td><td>&quot;q&quot; &amp; &#39;r&#39;</td>"), std::string::npos);
  EXPECT_NE(html.find("<code>&lt;/code&gt;&lt;img&gt;</code> and ` alone"), std::string::npos);
}

}  // namespace
}  // namespace ails::test

// The HTML evolution report of an archive whose text is hostile: every
// piece of it escaped, no script anywhere, and the parts the page promises.

#include "app/EvolveHtmlReport.h"
#include "tests/evolve/EvolveTestSupport.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using evolve::CandidateRecord;
using evolve::CandidateStatus;

const std::string kHostile = "</pre></details><script>alert(1)</script><img src=x onerror=alert(2)>\"'&";

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

struct SmallRun {
  evolve::Archive archive = evolve::Archive::create(freshPath("html-report.sqlite"), "{}");
  long long seed = 0, child = 0, broken = 0, rewrite = 0;

  SmallRun() {
    CandidateRecord s;
    s.op = "seed";
    s.source = "ruin seed() {\n    select(random_customer())\n}\n";
    s.description = kHostile;
    s.status = CandidateStatus::Evaluated;
    s.fitness = 1.5;
    seed = archive.insertCandidate(s);
    CandidateRecord c;
    c.generation = 1, c.op = "O3", c.parents = {seed}, c.status = CandidateStatus::Evaluated, c.fitness = 1.25;
    c.source = "ruin seed() {\n    // " + kHostile + "\n    select(random_customer())\n}\n";
    c.attempts = 2;
    child = archive.insertCandidate(c);
    CandidateRecord b;
    b.generation = 1, b.slot = 1, b.op = kHostile, b.parents = {seed, child}, b.status = CandidateStatus::Invalid;
    b.diagnostics = kHostile;
    broken = archive.insertCandidate(b);
    CandidateRecord r;
    r.generation = 1, r.slot = 2, r.op = "O1", r.parents = {seed}, r.status = CandidateStatus::EarlyStopped;
    r.source = "ruin other() {\n    let c = random_customer()\n    select(c)\n}\n";
    rewrite = archive.insertCandidate(r);
    evolve::EvaluationRecord e;
    e.candidate = child, e.instance = kHostile, e.seed = 7, e.result.gap = 1.25, e.result.error = kHostile;
    archive.insertEvaluation(e);
    archive.savePopulation(0, {seed});
    archive.savePopulation(1, {child, seed});
  }
};

TEST(EvolveHtmlReport, EscapesAllTheArchiveText) {
  SmallRun run;
  const std::string html = app::evolutionHtml(run.archive, "<svg id='plot'></svg>", "## Operators\n" + kHostile);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(html.find(kHostile), std::string::npos);
  const std::string escaped =
      "&lt;/pre&gt;&lt;/details&gt;&lt;script&gt;alert(1)&lt;/script&gt;&lt;img src=x "
      "onerror=alert(2)&gt;&quot;&#39;&amp;";
  // The seed's description; the child's code line in its code and its diff; the broken one's operator in its
  // summary and its lineage tooltip, and its diagnostics; the run's instance and error; the text report.
  EXPECT_EQ(count(html, escaped), 9u);
  // The only tags are the page's own.
  EXPECT_EQ(count(html, "<details"), 4u);
  EXPECT_EQ(count(html, "</details>"), 4u);
  EXPECT_EQ(count(html, "<pre"), count(html, "</pre>"));
}

TEST(EvolveHtmlReport, ForbidsScriptsAndLoadsAndHasItsParts) {
  SmallRun run;
  const std::string html = app::evolutionHtml(run.archive, "<?xml version='1.0'?>\n<svg id='plot'></svg>", "");
  EXPECT_NE(html.find("Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; base-uri "
                      "'none'; form-action 'none'\""),
            std::string::npos);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  EXPECT_NE(html.find("<svg id='plot'></svg>"), std::string::npos);
  EXPECT_NE(html.find("class='lineage'"), std::string::npos);
  // Each candidate links from the lineage and has an anchor inside its details.
  for (long long id : {run.seed, run.child, run.broken, run.rewrite}) {
    EXPECT_NE(html.find("<a href='#c" + std::to_string(id) + "'>"), std::string::npos) << id;
    EXPECT_EQ(count(html, "id=\"c" + std::to_string(id) + "\""), 1u) << id;
  }
  // The child's diff against the seed: one line added.
  EXPECT_NE(html.find("<b>@@ -1,3 +1,4 @@</b><span> ruin seed() {</span><ins>+    // "), std::string::npos);
  // The rewrite keeps only its closing brace of the seed: a note, no diff.
  EXPECT_NE(html.find("a rewrite: it keeps 1 of its 4 lines from <a href=\"#c" + std::to_string(run.seed) + "\">"),
            std::string::npos);
  EXPECT_EQ(count(html, "<pre class=\"diff\">"), 1u);
  EXPECT_NE(html.find("attempts: 2 (repair turns: 1)"), std::string::npos);
  EXPECT_NE(html.find("no program: the generator gave nothing that checks"), std::string::npos);
  EXPECT_NE(html.find("<h4>training runs (1)</h4>"), std::string::npos);
  // Generation 1's population: the child (new, bold) then the seed.
  EXPECT_NE(html.find("<span class=\"new\"><a href=\"#c" + std::to_string(run.child) + "\">"), std::string::npos);
}

}  // namespace
}  // namespace ails::test

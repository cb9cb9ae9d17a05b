#include "app/EvolveHtmlReport.h"

#include "app/HtmlEscape.h"
#include "app/LineDiff.h"
#include "app/LineageSvg.h"
#include "app/MarkdownHtml.h"
#include "app/NumberText.h"
#include "solver/InputError.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace ails::app {
namespace {

using evolve::CandidateRecord;

constexpr const char* kStyle = R"css(
body { font-family: "DejaVu Sans", sans-serif; font-size: 14px; margin: 16px 24px; color: #222; max-width: 1360px; }
h1 { font-size: 22px; margin: 0 0 8px; } h1 small { color: #777; font-weight: normal; }
h2 { font-size: 18px; border-bottom: 1px solid #ccc; margin-top: 28px; }
h3 { font-size: 15px; margin-top: 20px; } h4 { font-size: 13px; margin: 10px 0 4px; }
nav a { margin-right: 14px; }
svg { max-width: 100%; height: auto; display: block; }
table { border-collapse: collapse; margin: 6px 0; }
th, td { border: 1px solid #ddd; padding: 2px 7px; text-align: left; vertical-align: top; }
th { background: #f3f3f3; } .num { text-align: right; font-variant-numeric: tabular-nums; }
td.members a { margin-right: 2px; } td.members span { white-space: nowrap; margin-right: 10px; }
.new { font-weight: bold; }
details.cand { border-top: 1px solid #eee; padding: 2px 0; }
details.cand > summary { cursor: pointer; font-family: "DejaVu Sans Mono", monospace; font-size: 12.5px; }
.st { padding: 0 4px; border-radius: 3px; }
.st-evaluated { background: #d5f5e3; } .st-early_stopped { background: #eaf2f8; }
.st-duplicate, .st-rejected { background: #eee; } .st-faulty, .st-invalid { background: #fadbd8; }
.body { margin: 4px 0 12px 18px; }
pre { background: #fafafa; border: 1px solid #e5e5e5; padding: 6px 8px; overflow-x: auto; font-size: 12px;
      font-family: "DejaVu Sans Mono", monospace; margin: 4px 0; }
pre.diff > * { display: block; text-decoration: none; font-weight: normal; }
pre.diff ins { background: #e6ffec; color: #116329; } pre.diff del { background: #ffebe9; color: #82071e; }
pre.diff b { color: #6f42c1; }
table.runs td { text-align: right; font-variant-numeric: tabular-nums; padding: 1px 6px; font-size: 12px; }
table.runs td:nth-child(2), table.runs td:last-child, table.val td:first-child { text-align: left; }
table.val td:nth-child(2) { text-align: right; }
pre.diag { background: #fff8f0; }
.note { color: #666; }
)css";

std::string link(long long id) { return "<a href=\"#c" + std::to_string(id) + "\">#" + std::to_string(id) + "</a>"; }

std::string fitnessText(const CandidateRecord& c) { return c.fitness ? formatted(*c.fitness, "%.4f") + " %" : "-"; }

// The SVG element of a drawn picture (evolutionSvg writes no XML declaration; one would be skipped).
std::string svgElement(const std::string& svg) {
  const auto start = svg.find("<svg");
  return start == std::string::npos ? "<p class=\"note\">(no plot)</p>" : svg.substr(start);
}

// The diff against a parent, one element per run of lines of one kind (ins, del, or span for
// kept lines) so that the markup stays small beside the text. A child that keeps less than half
// of its lines from the parent is a rewrite of it: its diff would be both texts whole, which
// the child's code and the parent's entry show already, so a note stands in for it.
std::string diffHtml(const CandidateRecord& parent, const std::string& after) {
  const auto diff = diffLines(parent.source, after);
  std::size_t kept = 0, lines = 0, removed = 0;
  for (const auto& line : diff) {
    kept += line.kind == DiffLine::Kind::Same;
    lines += line.kind != DiffLine::Kind::Removed;
    removed += line.kind == DiffLine::Kind::Removed;
  }
  if (removed == 0 && kept == lines) return "<p class=\"note\">the same lines</p>\n";
  if (2 * kept < lines)
    return "<p class=\"note\">a rewrite: it keeps " + std::to_string(kept) + " of its " + std::to_string(lines) +
           " lines from " + link(parent.id) + " (no diff shown)</p>\n";
  std::string out = "<pre class=\"diff\">";
  for (const auto& h : diffHunks(diff, 3)) {
    out += "<b>@@ -" + std::to_string(h.beforeStart) + ',' + std::to_string(h.beforeCount) + " +" +
           std::to_string(h.afterStart) + ',' + std::to_string(h.afterCount) + " @@</b>";
    for (std::size_t k = 0; k < h.lines.size(); ++k) {
      const DiffLine::Kind kind = h.lines[k].kind;
      const char* tag = kind == DiffLine::Kind::Added ? "ins" : kind == DiffLine::Kind::Removed ? "del" : "span";
      const char mark = kind == DiffLine::Kind::Added ? '+' : kind == DiffLine::Kind::Removed ? '-' : ' ';
      const bool first = k == 0 || h.lines[k - 1].kind != kind;
      const bool last = k + 1 == h.lines.size() || h.lines[k + 1].kind != kind;
      out += first ? std::string("<") + tag + '>' : std::string("\n");
      out += mark + escapeHtml(h.lines[k].text);
      if (last) out += std::string("</") + tag + '>';
    }
  }
  return out + "</pre>\n";
}

std::string runsTable(const std::vector<evolve::EvaluationRecord>& runs) {
  std::ostringstream out;
  out << "<table class=\"runs\"><thead><tr><th>job</th><th>instance</th><th>seed</th><th>cost</th><th>gap %</th>"
         "<th>iterations</th><th>best at</th><th>CPU s</th><th>faulted calls</th><th>underfilled</th>"
         "<th>invalid ids</th><th>fault / error</th></tr></thead><tbody>\n";
  for (const auto& e : runs) {
    const auto& r = e.result;
    out << "<tr><td>" << e.job << "<td>" << escapeHtml(e.instance) << "<td>" << e.seed << "<td>"
        << formatted(r.cost, "%.0f") << "<td>" << formatted(r.gap, "%.3f") << "<td>" << r.iterations << "<td>"
        << r.iterationOfBest << "<td>" << formatted(r.cpuSeconds, "%.2f") << "<td>" << r.faults.faultedCalls << "<td>"
        << r.faults.underfilled << "<td>" << r.faults.invalidIds << "<td>"
        << escapeHtml(r.error.empty() ? r.lastFault : r.error) << "\n";
  }
  return out.str() + "</tbody></table>\n";
}

std::string validationTable(const std::vector<evolve::ValidationRunRecord>& runs) {
  std::ostringstream out;
  out << "<table class=\"runs val\"><thead><tr><th>instance</th><th>seed</th><th>iterations</th><th>cost</th>"
         "<th>gap %</th><th>CPU s</th><th>error</th></tr></thead><tbody>\n";
  for (const auto& v : runs)
    out << "<tr><td>" << escapeHtml(v.instance) << "<td>" << v.seed << "<td>" << v.iterations << "<td>"
        << formatted(v.cost, "%.0f") << "<td>" << formatted(v.gap, "%.3f") << "<td>" << formatted(v.cpuSeconds, "%.2f")
        << "<td>" << escapeHtml(v.error) << "\n";
  return out.str() + "</tbody></table>\n";
}

struct Runs {
  std::map<long long, std::vector<evolve::EvaluationRecord>> evaluations;
  std::map<long long, std::vector<evolve::ValidationRunRecord>> validations;
};

std::string candidateHtml(const CandidateRecord& c, const std::map<long long, const CandidateRecord*>& byId,
                          const Runs& runs) {
  const std::string status = evolve::statusName(c.status);
  std::ostringstream out;
  out << "<details class=\"cand\"><summary>" << link(c.id) << " generation " << c.generation << " slot " << c.slot
      << " " << escapeHtml(c.op) << " <span class=\"st st-" << status << "\">" << status << "</span> "
      << fitnessText(c);
  if (!c.parents.empty()) {
    out << " &larr;";
    for (long long p : c.parents) out << ' ' << link(p);
  }
  out << "</summary>\n<div class=\"body\" id=\"c" << c.id << "\">\n";
  if (!c.description.empty()) out << "<p>" << escapeHtml(c.description) << "</p>\n";
  std::vector<std::string> facts;
  if (c.attempts > 1)
    facts.push_back("attempts: " + std::to_string(c.attempts) + " (repair turns: " + std::to_string(c.attempts - 1) +
                    ")");
  if (c.duplicateOf) facts.push_back("duplicate of " + link(c.duplicateOf));
  if (!facts.empty()) {
    out << "<p class=\"note\">";
    for (std::size_t k = 0; k < facts.size(); ++k) out << (k ? "; " : "") << facts[k];
    out << "</p>\n";
  }
  if (!c.diagnostics.empty()) out << "<pre class=\"diag\">" << escapeHtml(c.diagnostics) << "</pre>\n";
  if (c.source.empty()) {
    out << "<p class=\"note\">no program: the generator gave nothing that checks</p>\n";
  } else {
    out << "<h4>code</h4>\n<pre class=\"code\">" << escapeHtml(c.source) << "</pre>\n";
    for (long long p : c.parents) {
      const auto it = byId.find(p);
      if (it == byId.end()) {
        out << "<h4>against parent #" << p << "</h4>\n<p class=\"note\">not in the archive</p>\n";
        continue;
      }
      out << "<h4>against parent " << link(p) << " (" << escapeHtml(it->second->op) << ", " << fitnessText(*it->second)
          << ")</h4>\n"
          << diffHtml(*it->second, c.source);
    }
  }
  if (const auto it = runs.evaluations.find(c.id); it != runs.evaluations.end())
    out << "<h4>training runs (" << it->second.size() << ")</h4>\n" << runsTable(it->second);
  if (const auto it = runs.validations.find(c.id); it != runs.validations.end())
    out << "<h4>validation runs (" << it->second.size() << ")</h4>\n" << validationTable(it->second);
  out << "</div></details>\n";
  return out.str();
}

std::string populationTable(const std::vector<std::vector<long long>>& populations,
                            const std::map<long long, const CandidateRecord*>& byId) {
  std::ostringstream out;
  out << "<p class=\"note\">Members best first, with their mean gap %; bold: new in that generation.</p>\n"
      << "<table><thead><tr><th class=\"num\">generation</th><th>members</th></tr></thead><tbody>\n";
  for (std::size_t g = 0; g < populations.size(); ++g) {
    out << "<tr><td class=\"num\">" << g << "</td><td class=\"members\">";
    for (long long id : populations[g]) {
      const auto it = byId.find(id);
      const bool fresh = it != byId.end() && it->second->generation == static_cast<int>(g);
      out << "<span" << (fresh ? " class=\"new\"" : "") << '>' << link(id) << ' '
          << (it == byId.end() || !it->second->fitness ? std::string("?") : formatted(*it->second->fitness, "%.4f"))
          << "</span> ";
    }
    out << "</td></tr>\n";
  }
  return out.str() + "</tbody></table>\n";
}

}  // namespace

std::string evolutionHtml(const evolve::Archive& archive, const std::string& plotSvg, const std::string& textReport) {
  const auto candidates = archive.candidates();
  std::map<long long, const CandidateRecord*> byId;
  for (const auto& c : candidates) byId[c.id] = &c;
  std::vector<std::vector<long long>> populations;
  while (const auto members = archive.population(static_cast<int>(populations.size()))) populations.push_back(*members);
  Runs runs;
  for (auto& e : archive.allEvaluations()) runs.evaluations[e.candidate].push_back(std::move(e));
  for (auto& v : archive.validationRuns()) runs.validations[v.candidate].push_back(std::move(v));

  // The text report's opening lines go on top, its sections under "Statistics".
  const auto sections = textReport.find("\n## ");
  const std::string summary = textReport.substr(0, sections);
  const std::string tables = sections == std::string::npos ? "" : textReport.substr(sections);
  const std::string name = escapeHtml(std::filesystem::path(archive.path()).filename().string());

  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
          "base-uri 'none'; form-action 'none'\">\n"
       << "<title>Evolution report: " << name << "</title>\n<style>" << kStyle << "</style></head>\n<body>\n"
       << "<h1>Evolution report <small>" << name << "</small></h1>\n"
       << markdownToHtml(summary)
       << "<nav><a href=\"#evolution\">evolution</a><a href=\"#lineage\">lineage</a><a "
          "href=\"#population\">population</a><a href=\"#statistics\">statistics</a><a "
          "href=\"#candidates\">candidates</a></nav>\n"
       << "<h2 id=\"evolution\">Evolution</h2>\n"
       << svgElement(plotSvg) << "<h2 id=\"lineage\">Lineage</h2>\n"
       << lineageSvg(candidates, populations) << "<h2 id=\"population\">Population per generation</h2>\n"
       << populationTable(populations, byId) << "<h2 id=\"statistics\">Statistics</h2>\n"
       << markdownToHtml(tables) << "<h2 id=\"candidates\">Candidates (" << candidates.size() << ")</h2>\n"
       << "<p class=\"note\">Each with its code, its line diff against each parent and its runs.</p>\n";
  for (const auto& c : candidates) html << candidateHtml(c, byId, runs);
  html << "</body></html>\n";
  return html.str();
}

void writeEvolutionHtml(const std::string& path, const evolve::Archive& archive, const std::string& plotSvg,
                        const std::string& textReport) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw solver::inputErrorIn(path, "cannot open for writing");
  out << evolutionHtml(archive, plotSvg, textReport);
  out.close();
  if (!out) throw solver::inputErrorIn(path, "cannot write the HTML report");
}

}  // namespace ails::app

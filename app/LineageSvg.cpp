#include "app/LineageSvg.h"

#include "app/HtmlEscape.h"
#include "app/NumberText.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace ails::app {
namespace {

using evolve::CandidateRecord;
using evolve::CandidateStatus;

constexpr double kMaxBow = 30;  // px: how far a strong edge curves above its ends, at most

std::string number(double value) { return formatted(value, "%.1f"); }

// Every candidate `from` descends from, and those themselves.
std::set<long long> ancestry(const std::vector<long long>& from,
                             const std::map<long long, const CandidateRecord*>& byId) {
  std::set<long long> seen;
  std::vector<long long> todo = from;
  while (!todo.empty()) {
    const long long id = todo.back();
    todo.pop_back();
    if (!byId.count(id) || !seen.insert(id).second) continue;
    for (long long p : byId.at(id)->parents) todo.push_back(p);
  }
  return seen;
}

// Better first: fitness, then the statuses that got furthest, then id.
bool better(const CandidateRecord* a, const CandidateRecord* b) {
  if (a->fitness && b->fitness && *a->fitness != *b->fitness) return *a->fitness < *b->fitness;
  if (a->fitness.has_value() != b->fitness.has_value()) return a->fitness.has_value();
  if (a->status != b->status) return static_cast<int>(a->status) > static_cast<int>(b->status);
  return a->id < b->id;
}

const char* statusFill(CandidateStatus status) {
  switch (status) {
    case CandidateStatus::Evaluated: return "#666";
    case CandidateStatus::EarlyStopped: return "#aaa";
    default: return "#fff";  // no fitness: duplicate, faulty, invalid, rejected, unfinished
  }
}

}  // namespace

std::string lineageSvg(const std::vector<CandidateRecord>& candidates,
                       const std::vector<std::vector<long long>>& populations) {
  std::map<long long, const CandidateRecord*> byId;
  std::map<int, std::vector<const CandidateRecord*>> columns;
  for (const auto& c : candidates) byId[c.id] = &c, columns[c.generation].push_back(&c);
  for (auto& [g, column] : columns) std::sort(column.begin(), column.end(), better);

  const CandidateRecord* best = nullptr;
  for (const auto& c : candidates)
    if (c.fitness && (!best || *c.fitness < *best->fitness)) best = &c;
  const std::vector<long long> finalPopulation = populations.empty() ? std::vector<long long>{} : populations.back();
  const std::set<long long> finalMembers(finalPopulation.begin(), finalPopulation.end());
  const std::set<long long> ofFinal = ancestry(finalPopulation, byId);
  const std::set<long long> ofBest = best ? ancestry({best->id}, byId) : std::set<long long>{};

  std::size_t rows = 1;
  for (const auto& [g, column] : columns) rows = std::max(rows, column.size());
  const int lastGeneration = columns.empty() ? 0 : columns.rbegin()->first;
  const double left = 40, top = 44 + kMaxBow / 2, bottom = 40, right = 20;
  const double colWidth = std::clamp(1240.0 / (lastGeneration + 1), 10.0, 80.0);
  const double rowHeight = 14, radius = std::min(4.5, colWidth / 3);
  const double width = left + colWidth * (lastGeneration + 1) + right;
  const double height = top + rowHeight * static_cast<double>(rows) + bottom;

  std::map<long long, std::pair<double, double>> at;
  for (const auto& [g, column] : columns)
    for (std::size_t k = 0; k < column.size(); ++k)
      at[column[k]->id] = {left + colWidth * (g + 0.5), top + rowHeight * (static_cast<double>(k) + 0.5)};

  // One path per kind of edge, the strong ones drawn last and bowed upwards by the
  // generations they span, so that those along the top row do not hide behind its nodes.
  std::ostringstream faint, ofFinalEdges, ofBestEdges;
  for (const auto& c : candidates)
    for (long long p : c.parents) {
      if (!at.count(p)) continue;
      const auto [x0, y0] = at[p];
      const auto [x1, y1] = at[c.id];
      if (!ofFinal.count(c.id)) {
        faint << 'M' << number(x0) << ' ' << number(y0) << 'L' << number(x1) << ' ' << number(y1);
        continue;
      }
      const double bow = std::min(kMaxBow, 4 + 2 * (x1 - x0) / colWidth);
      (ofBest.count(c.id) ? ofBestEdges : ofFinalEdges)
          << 'M' << number(x0) << ' ' << number(y0) << 'Q' << number((x0 + x1) / 2) << ' '
          << number(std::min(y0, y1) - bow) << ' ' << number(x1) << ' ' << number(y1);
    }

  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' class='lineage' viewBox='0 0 " << number(width) << ' '
      << number(height) << "' width='" << number(width) << "' height='" << number(height)
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << left << "' y='16' font-size='15'>Lineage: one column per generation, best at the top</text>\n"
      << "<text x='" << left << "' y='34' fill='#c0392b'>&#9679; the best candidate's ancestry</text>"
      << "<text x='" << left + 220 << "' y='34' fill='#2471a3'>&#9679; ancestors of the final population</text>"
      << "<text x='" << left + 470
      << "' y='34' fill='#777'>&#9675; others (filled: evaluated; light: stopped "
         "early; hollow: no fitness); ring: in the final population</text>\n";
  for (int g = 0; g <= lastGeneration; g += lastGeneration >= 20 ? 5 : 1)
    svg << "<text x='" << number(left + colWidth * (g + 0.5)) << "' y='" << number(height - bottom + 16)
        << "' text-anchor='middle'>" << g << "</text>\n";
  svg << "<text x='" << number(left + colWidth * (lastGeneration + 1) / 2) << "' y='" << number(height - 6)
      << "' text-anchor='middle'>generation</text>\n"
      << "<path fill='none' stroke='#bbb' stroke-opacity='0.18' stroke-width='0.5' d='" << faint.str() << "'/>\n"
      << "<path fill='none' stroke='#2471a3' stroke-opacity='0.6' stroke-width='1.2' d='" << ofFinalEdges.str()
      << "'/>\n<path fill='none' stroke='#c0392b' stroke-width='2' d='" << ofBestEdges.str() << "'/>\n";
  for (const auto& c : candidates) {
    const auto [x, y] = at[c.id];
    const char* fill = ofBest.count(c.id) ? "#c0392b" : ofFinal.count(c.id) ? "#2471a3" : statusFill(c.status);
    const bool member = finalMembers.count(c.id) > 0;
    svg << "<a href='#c" << c.id << "'><circle cx='" << number(x) << "' cy='" << number(y) << "' r='"
        << number(best == &c ? radius * 1.5 : radius) << "' fill='" << fill << "' stroke='"
        << (member ? "#000" : "#888") << "' stroke-width='" << (member ? 1.6 : 0.6) << "'><title>#" << c.id
        << " generation " << c.generation << ' ' << escapeHtml(c.op) << ' ' << evolve::statusName(c.status);
    if (c.fitness) svg << ' ' << formatted(*c.fitness, "%.4f") << " %";
    svg << "</title></circle></a>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace ails::app

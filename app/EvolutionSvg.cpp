// The evolution plot: every candidate in the order it was made, at its value

#include "app/NumberText.h"  // (evaluated: its mean gap; stopped early: the mean of the runs it had;
// duplicate: its original's value), or in a band above the values when it has
// none (faulty, invalid, rejected, unfinished); generations as shaded columns;
// the best so far and the population's worst as step lines.
#include "app/EvolveReport.h"
#include "app/SvgPlot.h"
#include "evolve/EvolveConfig.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

namespace ails::app {
namespace {

using evolve::CandidateStatus;

struct Look {
  CandidateStatus status;
  const char* legend;
  const char* colour;
  char shape;  // o circle, ^ triangle, d diamond, x cross, + plus, s square, c open circle
};

const std::vector<Look>& looks() {
  static const std::vector<Look> all{
      {CandidateStatus::Evaluated, "evaluated: mean gap", "#0072B2", 'o'},
      {CandidateStatus::EarlyStopped, "stopped early: mean of its first runs", "#E69F00", '^'},
      {CandidateStatus::Duplicate, "duplicate: at its original's value", "#CC79A7", 'd'},
      {CandidateStatus::Faulty, "faulty", "#D55E00", 'x'},
      {CandidateStatus::Invalid, "invalid: did not check", "#000000", '+'},
      {CandidateStatus::Rejected, "rejected by the pre-screen", "#56B4E9", 's'},
      {CandidateStatus::Pending, "not finished", "#8c8c8c", 'c'},
  };
  return all;
}

const Look& lookOf(CandidateStatus status) {
  if (status == CandidateStatus::Generated) status = CandidateStatus::Pending;
  for (const Look& l : looks())
    if (l.status == status) return l;
  return looks().back();
}

std::string marker(const Look& look, double x, double y, const std::string& tooltip) {
  const double s = 3.2;
  std::ostringstream out;
  auto at = [&](char command, double dx, double dy) { out << command << coord(x + dx) << ',' << coord(y + dy) << ' '; };
  const char* kind = evolve::statusName(look.status);
  if (look.shape == 'o' || look.shape == 'c') {
    out << "<circle class='candidate " << kind << "' cx='" << coord(x) << "' cy='" << coord(y) << "' r='" << coord(s)
        << (look.shape == 'o' ? "' fill-opacity='0.85' fill='" : "' fill='none' stroke='") << look.colour << "'><title>"
        << tooltip << "</title></circle>\n";
    return out.str();
  }
  out << "<path class='candidate " << kind << "' d='";
  switch (look.shape) {
    case '^': at('M', 0, -s), at('L', s, s * 0.8), at('L', -s, s * 0.8), out << 'Z'; break;
    case 'd': at('M', 0, -s), at('L', s, 0), at('L', 0, s), at('L', -s, 0), out << 'Z'; break;
    case 'x': at('M', -s, -s), at('L', s, s), at('M', -s, s), at('L', s, -s); break;
    case '+': at('M', -s, 0), at('L', s, 0), at('M', 0, -s), at('L', 0, s); break;
    default: at('M', -s, -s), at('L', s, -s), at('L', s, s), at('L', -s, s), out << 'Z';
  }
  out << "' fill='none' stroke='" << look.colour << "' stroke-width='1.2'><title>" << tooltip << "</title></path>\n";
  return out.str();
}

struct Placed {
  const evolve::CandidateRecord* candidate;
  int sample;                   // 1-based, in the order made
  std::optional<double> value;  // where it sits on the gap axis; none: in the band
};

std::vector<Placed> place(const std::vector<evolve::CandidateRecord>& candidates,
                          const std::vector<evolve::EvaluationRecord>& runs) {
  std::map<long long, std::pair<double, int>> gapSums;
  for (const auto& e : runs) gapSums[e.candidate].first += e.result.gap, ++gapSums[e.candidate].second;
  std::map<long long, const evolve::CandidateRecord*> byId;
  for (const auto& c : candidates) byId[c.id] = &c;
  auto ownValue = [&](const evolve::CandidateRecord& c) -> std::optional<double> {
    if (c.status == CandidateStatus::Evaluated && c.fitness) return c.fitness;
    if (c.status == CandidateStatus::EarlyStopped)
      if (auto it = gapSums.find(c.id); it != gapSums.end()) return it->second.first / it->second.second;
    return std::nullopt;
  };
  std::vector<Placed> placed;
  int sample = 0;
  for (const auto& c : candidates) {
    const evolve::CandidateRecord* original = &c;
    for (int hops = 0; original->status == CandidateStatus::Duplicate && hops < 1000; ++hops) {
      auto it = byId.find(original->duplicateOf);
      if (it == byId.end()) break;
      original = it->second;
    }
    placed.push_back({&c, ++sample, ownValue(*original)});
  }
  return placed;
}

std::string tooltip(const Placed& p) {
  const auto& c = *p.candidate;
  std::ostringstream text;
  text << '#' << c.id << " generation " << c.generation << ' ' << c.op << ": " << evolve::statusName(c.status);
  if (c.status == CandidateStatus::Duplicate) text << " of #" << c.duplicateOf;
  if (p.value) text << ", " << formatted(*p.value, "%.3f") << " %";
  return escapeHtml(text.str());
}

}  // namespace

std::string evolutionSvg(const evolve::Archive& archive) {
  const std::vector<evolve::CandidateRecord> candidates = archive.candidates();
  const std::vector<Placed> placed = place(candidates, archive.allEvaluations());
  const int total = static_cast<int>(candidates.size());

  std::vector<CandidateStatus> bandRows;  // statuses of the candidates without a value, in legend order
  for (const Look& l : looks())
    if (std::any_of(placed.begin(), placed.end(),
                    [&](const Placed& p) { return !p.value && lookOf(p.candidate->status).status == l.status; }))
      bandRows.push_back(l.status);

  // The population's worst after each generation, and the best evaluated so far.
  const evolve::EvolveConfig config = evolve::configFromJson(archive.config());
  std::map<long long, double> fitnessOf;
  for (const auto& c : candidates)
    if (c.fitness) fitnessOf[c.id] = *c.fitness;
  std::vector<std::pair<double, double>> worst, best;
  int made = 0;
  for (int g = 0; g <= config.generations; ++g) {
    const auto members = archive.population(g);
    if (!members || members->empty()) break;
    for (const auto& c : candidates) made += c.generation == g;
    if (auto it = fitnessOf.find(members->back()); it != fitnessOf.end()) worst.emplace_back(made + 0.5, it->second);
  }
  double bestSoFar = std::numeric_limits<double>::infinity();
  for (const Placed& p : placed)
    if (p.candidate->status == CandidateStatus::Evaluated && p.value && *p.value < bestSoFar)
      bestSoFar = *p.value, best.emplace_back(p.sample, bestSoFar);

  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Placed& p : placed)
    if (p.value) lo = std::min(lo, *p.value), hi = std::max(hi, *p.value);
  for (auto [x, y] : worst) lo = std::min(lo, y), hi = std::max(hi, y);
  if (!std::isfinite(lo)) lo = 0, hi = 1;

  const double width = 1040, height = 620, left = 84, legendWidth = 290, row = 13;
  const double stripTop = 40, bandTop = stripTop + 20, bandHeight = row * static_cast<double>(bandRows.size());
  const double frameTop = bandTop + bandHeight + (bandRows.empty() ? 0 : 10);
  Frame frame{left, frameTop, width - left - legendWidth, height - frameTop - 56, {}, {}};
  frame.x = linearScale(1, std::max(total, 2), left, left + frame.width, 0.01, 8);
  frame.y = linearScale(lo, hi, frameTop + frame.height, frameTop, 0.05, 6);
  const double right = left + frame.width, bottom = frameTop + frame.height;

  std::ostringstream svg;
  svg << svgHeader(width, height) << "<text x='" << left
      << "' y='24' font-size='16'>Evolution of ruin heuristics: " << total << " candidates</text>\n";

  // Generations: alternate columns shaded, a boundary line and the number of every k-th.
  std::vector<std::pair<int, int>> spans;  // generation, first sample
  for (const Placed& p : placed)
    if (spans.empty() || spans.back().first != p.candidate->generation)
      spans.emplace_back(p.candidate->generation, p.sample);
  const double perGeneration = spans.empty() ? 1 : frame.width / static_cast<double>(spans.size());
  int every = 1;
  for (int k : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000})
    if (k * perGeneration >= 22) {
      every = k;
      break;
    }
  svg << "<g class='generations'>\n";
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const double x0 = frame.x.at(spans[i].second - 0.5);
    const double x1 = frame.x.at((i + 1 < spans.size() ? spans[i + 1].second : total + 1) - 0.5);
    if (i % 2) {
      svg << "<rect x='" << coord(x0) << "' y='" << coord(bandTop) << "' width='" << coord(x1 - x0) << "' height='"
          << coord(bottom - bandTop) << "' fill='#f1f1f1'/>\n";
    }
    if (i)
      svg << "<line class='generation-boundary' x1='" << coord(x0) << "' y1='" << coord(bandTop) << "' x2='"
          << coord(x0) << "' y2='" << coord(bottom) << "' stroke='#c8c8c8' stroke-width='0.6'/>\n";
    if (spans[i].first % every == 0)
      svg << "<text class='generation-label' x='" << coord((x0 + x1) / 2) << "' y='" << coord(stripTop + 14)
          << "' text-anchor='middle' font-size='10'>" << spans[i].first << "</text>\n";
  }
  svg << "<text x='" << coord(left - 6) << "' y='" << coord(stripTop + 14)
      << "' text-anchor='end' font-size='10'>generation</text>\n</g>\n";
  drawFrame(svg, frame, "candidate, in the order made", "mean gap to BKS (%)");

  // The band: a row per status of the candidates without a value.
  for (std::size_t r = 0; r < bandRows.size(); ++r)
    svg << "<text x='" << coord(left - 6) << "' y='" << coord(bandTop + row * (r + 0.5) + 3.5)
        << "' text-anchor='end' font-size='10'>" << evolve::statusName(bandRows[r]) << "</text>\n";
  if (!bandRows.empty())
    svg << "<rect x='" << coord(left) << "' y='" << coord(bandTop) << "' width='" << coord(frame.width) << "' height='"
        << coord(bandHeight) << "' fill='none' stroke='#999' stroke-dasharray='2 2'/>\n";

  auto stepLine = [&](const std::vector<std::pair<double, double>>& points, const std::string& style) {
    if (points.empty()) return;
    svg << "<polyline fill='none' " << style << " points='";
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (k) svg << coord(frame.x.at(points[k].first)) << ',' << coord(frame.y.at(points[k - 1].second)) << ' ';
      svg << coord(frame.x.at(points[k].first)) << ',' << coord(frame.y.at(points[k].second)) << ' ';
    }
    svg << coord(right) << ',' << coord(frame.y.at(points.back().second)) << "'/>\n";
  };
  stepLine(worst, "class='worst' stroke='#009E73' stroke-width='1.5' stroke-dasharray='6 3'");

  // Evaluated ones last, on top of the many early-stopped and duplicate markers.
  svg << "<g class='candidates'>\n";
  for (int pass = 0; pass < 2; ++pass)
    for (const Placed& p : placed) {
      const bool evaluated = p.candidate->status == CandidateStatus::Evaluated && p.value;
      if (evaluated != (pass == 1)) continue;
      const Look& look = lookOf(p.candidate->status);
      double y;
      if (p.value) {
        y = frame.y.at(*p.value);
      } else {
        const auto r = std::find(bandRows.begin(), bandRows.end(), look.status) - bandRows.begin();
        y = bandTop + row * (static_cast<double>(r) + 0.5);
      }
      svg << marker(look, frame.x.at(p.sample), y, tooltip(p));
    }
  svg << "</g>\n";
  stepLine(best, "class='best' stroke='#000000' stroke-width='2'");

  // The legend: each kind with its count, then the lines.
  const double lx = right + 18;
  double ly = frameTop + 4;
  svg << "<g class='legend' font-size='11'>\n";
  for (const Look& l : looks()) {
    const int count = static_cast<int>(std::count_if(
        candidates.begin(), candidates.end(), [&](const auto& c) { return lookOf(c.status).status == l.status; }));
    if (count == 0 && l.status != CandidateStatus::Invalid && l.status != CandidateStatus::Faulty) continue;
    const std::string text = std::string(l.legend) + " (" + std::to_string(count) + ")";
    std::string m = marker(l, lx + 6, ly - 4, text);
    m.replace(m.find("class='candidate "), 17, "class='legend-marker ");
    svg << m << "<text class='legend-kind' x='" << coord(lx + 16) << "' y='" << coord(ly) << "'>" << escapeHtml(text)
        << "</text>\n";
    ly += 18;
  }
  if (!bandRows.empty()) {
    svg << "<text x='" << coord(lx) << "' y='" << coord(ly) << "' fill='#555'>(no value: in the band on top)</text>\n";
    ly += 18;
  }
  ly += 6;
  svg << "<line x1='" << coord(lx) << "' y1='" << coord(ly - 4) << "' x2='" << coord(lx + 12) << "' y2='"
      << coord(ly - 4) << "' stroke='#000000' stroke-width='2'/><text x='" << coord(lx + 16) << "' y='" << coord(ly)
      << "'>best evaluated so far</text>\n";
  ly += 18;
  svg << "<line x1='" << coord(lx) << "' y1='" << coord(ly - 4) << "' x2='" << coord(lx + 12) << "' y2='"
      << coord(ly - 4) << "' stroke='#009E73' stroke-width='1.5' stroke-dasharray='6 3'/><text x='" << coord(lx + 16)
      << "' y='" << coord(ly) << "'>worst in the population</text>\n";
  ly += 18;
  svg << "<rect x='" << coord(lx) << "' y='" << coord(ly - 10) << "' width='12' height='10' fill='#f1f1f1' "
      << "stroke='#c8c8c8'/><text x='" << coord(lx + 16) << "' y='" << coord(ly) << "'>a generation (" << spans.size()
      << ")</text>\n</g>\n</svg>\n";
  return svg.str();
}

void writeEvolutionSvg(const evolve::Archive& archive, const std::string& path) {
  saveSvg(path, evolutionSvg(archive));
}

}  // namespace ails::app

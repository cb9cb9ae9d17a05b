#include "app/SvgPlot.h"

#include "solver/InputError.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace ails::app {

std::string coord(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", value);
  return buf;
}

const std::vector<std::string>& okabeIto() {
  static const std::vector<std::string> colours{"#0072B2", "#E69F00", "#009E73", "#D55E00",
                                                "#CC79A7", "#56B4E9", "#000000", "#F0E442"};
  return colours;
}

const std::vector<std::string>& tableau9() {
  // Reordered so that each colour and the next are unlike (no red before pink, purple before pink).
  static const std::vector<std::string> colours{"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2",
                                                "#edc948", "#b07aa1", "#9c755f", "#ff9da7"};
  return colours;
}

namespace {

double niceStep(double range, int target) {
  const double raw = range / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * magnitude;  // the nearest of 1, 2, 5, 10
}

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double step = niceStep(hi - lo, target);
  std::vector<double> ticks;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; ++k)
    ticks.push_back(k == 0 ? 0.0 : k * step);  // k * step, not a sum, so no drift; no "-0"
  return ticks;
}

std::vector<double> logTicks(double lo, double hi) {
  const int first = static_cast<int>(std::floor(std::log10(lo))), last = static_cast<int>(std::ceil(std::log10(hi)));
  auto within = [&](double v) { return v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9); };
  std::vector<double> powers, fine;
  for (int e = first; e <= last; ++e)
    for (double m : {1.0, 2.0, 5.0})
      if (const double v = m * std::pow(10.0, e); within(v)) {
        fine.push_back(v);
        if (m == 1.0) powers.push_back(v);
      }
  return powers.size() >= 3 ? powers : fine;
}

std::string tickLabel(double value, double spacing) {
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(spacing) + 1e-9)), 0, 9);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  const std::string text = buf;
  return text.find_first_not_of("-0.") == std::string::npos ? std::string(1, '0') : text;
}

double Scale::at(double value) const {
  if (log) {
    const double v = std::max(value, lo);
    return from + (std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo)) * (to - from);
  }
  return from + (value - lo) / (hi - lo) * (to - from);
}

std::string Scale::label(double tick) const {
  if (log) return tickLabel(tick, tick);
  return tickLabel(tick, ticks.size() > 1 ? ticks[1] - ticks[0] : std::max(std::abs(tick), 1.0));
}

Scale linearScale(double lo, double hi, double from, double to, double padding, int targetTicks) {
  if (!(hi > lo)) {
    const double half = std::max(std::abs(lo) * 0.1, 0.5);
    lo -= half, hi += half;
  }
  const double pad = (hi - lo) * padding;
  Scale s{lo - pad, hi + pad, from, to, false, {}};
  s.ticks = niceTicks(s.lo, s.hi, targetTicks);
  return s;
}

Scale logScale(double lo, double hi, double from, double to, double padding) {
  if (!(hi > lo)) hi = lo * 10;
  Scale s{lo / padding, hi * padding, from, to, true, {}};
  s.ticks = logTicks(s.lo, s.hi);
  return s;
}

void drawFrame(std::ostringstream& svg, const Frame& f, const std::string& xLabel, const std::string& yLabel) {
  const double bottom = f.top + f.height, right = f.left + f.width;
  svg << "<g class='grid' stroke='#e4e4e4' stroke-width='1'>\n";
  for (double t : f.x.ticks)
    svg << "<line x1='" << coord(f.x.at(t)) << "' y1='" << coord(f.top) << "' x2='" << coord(f.x.at(t)) << "' y2='"
        << coord(bottom) << "'/>\n";
  for (double t : f.y.ticks)
    svg << "<line x1='" << coord(f.left) << "' y1='" << coord(f.y.at(t)) << "' x2='" << coord(right) << "' y2='"
        << coord(f.y.at(t)) << "'/>\n";
  svg << "</g>\n<rect x='" << coord(f.left) << "' y='" << coord(f.top) << "' width='" << coord(f.width) << "' height='"
      << coord(f.height) << "' fill='none' stroke='#555'/>\n";
  svg << "<g class='x-ticks' text-anchor='middle'>\n";
  for (double t : f.x.ticks)
    svg << "<text x='" << coord(f.x.at(t)) << "' y='" << coord(bottom + 16) << "'>" << f.x.label(t) << "</text>\n";
  svg << "</g>\n<g class='y-ticks' text-anchor='end'>\n";
  for (double t : f.y.ticks)
    svg << "<text x='" << coord(f.left - 6) << "' y='" << coord(f.y.at(t) + 4) << "'>" << f.y.label(t) << "</text>\n";
  svg << "</g>\n<text x='" << coord(f.left + f.width / 2) << "' y='" << coord(bottom + 36) << "' text-anchor='middle'>"
      << escapeHtml(xLabel) << "</text>\n";
  const double midY = f.top + f.height / 2, titleX = f.left - 52;
  svg << "<text x='" << coord(titleX) << "' y='" << coord(midY) << "' transform='rotate(-90 " << coord(titleX) << ' '
      << coord(midY) << ")' text-anchor='middle'>" << escapeHtml(yLabel) << "</text>\n";
}

std::string svgHeader(double width, double height) {
  std::ostringstream out;
  out << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 " << width << ' ' << height << "' width='" << width
      << "' height='" << height << "' font-family='DejaVu Sans, Arial, sans-serif' font-size='12'>\n"
      << "<rect width='100%' height='100%' fill='white'/>\n";
  return out.str();
}

void saveSvg(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw solver::inputErrorIn(path, "cannot open for writing");
  out << text;
  if (!out.flush()) throw solver::inputErrorIn(path, "cannot write");
}

}  // namespace ails::app

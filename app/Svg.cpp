#include "app/Svg.h"

#include "solver/InputError.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace ails::app {
namespace {

std::string colour(int index) {
  std::ostringstream out;
  out << "hsl(" << (index * 137) % 360 << ",70%,42%)";
  return out.str();
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

std::string tick(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", value);
  return buf;
}

void save(const std::string& path, const std::string& body) {
  std::ofstream out(path);
  if (!out) throw solver::InputError(path + ": cannot open for writing");
  out << body;
}

}  // namespace

void writeRouteMap(const std::string& path, const solver::Instance& instance, const solver::Solution& solution,
                   const std::string& title) {
  if (!instance.hasCoordinates()) throw solver::InputError(path + ": the instance has no coordinates to draw");
  double minX = std::numeric_limits<double>::infinity(), maxX = -minX, minY = minX, maxY = -minX;
  for (int i = 0; i < instance.numNodes(); ++i) {
    minX = std::min(minX, instance.x(i)), maxX = std::max(maxX, instance.x(i));
    minY = std::min(minY, instance.y(i)), maxY = std::max(maxY, instance.y(i));
  }
  const double size = 900, margin = 30;
  const double scale = (size - 2 * margin) / std::max({maxX - minX, maxY - minY, 1e-9});
  auto px = [&](int i) { return margin + (instance.x(i) - minX) * scale; };
  auto py = [&](int i) { return size - margin - (instance.y(i) - minY) * scale; };  // y up
  const double radius = std::clamp(600.0 / std::sqrt(instance.numNodes()), 0.6, 4.0);

  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 " << size << ' ' << size + 30 << "' width='" << size
      << "' height='" << size + 30 << "'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << margin << "' y='20' font-family='sans-serif' font-size='16'>" << escape(title)
      << "</text>\n<g transform='translate(0,30)'>\n";
  int r = 0;
  for (const auto& route : solution.routes) {
    if (route.empty()) continue;
    svg << "<polyline fill='none' stroke='" << colour(r) << "' stroke-width='" << radius / 2 << "' points='" << px(0)
        << ',' << py(0);
    for (int c : route) svg << ' ' << px(c) << ',' << py(c);
    svg << ' ' << px(0) << ',' << py(0) << "'/>\n";
    for (int c : route)
      svg << "<circle cx='" << px(c) << "' cy='" << py(c) << "' r='" << radius << "' fill='" << colour(r) << "'/>\n";
    ++r;
  }
  svg << "<rect x='" << px(0) - 6 << "' y='" << py(0) - 6 << "' width='12' height='12' fill='black'/>\n</g>\n</svg>\n";
  save(path, svg.str());
}

void writeCurves(const std::string& path, const std::vector<Curve>& curves, const std::string& title,
                 const std::string& xLabel, const std::string& yLabel) {
  double minX = std::numeric_limits<double>::infinity(), maxX = -minX, minY = minX, maxY = -minX;
  for (const auto& c : curves)
    for (auto [x, y] : c.points) {
      minX = std::min(minX, x), maxX = std::max(maxX, x);
      minY = std::min(minY, y), maxY = std::max(maxY, y);
    }
  if (!std::isfinite(minX)) minX = 0, maxX = 1, minY = 0, maxY = 1;
  if (maxY - minY < 1e-12) maxY = minY + 1;
  if (maxX - minX < 1e-12) maxX = minX + 1;
  const double width = 900, height = 520, left = 80, right = 200, top = 40, bottom = 50;
  auto px = [&](double x) { return left + (x - minX) / (maxX - minX) * (width - left - right); };
  auto py = [&](double y) { return height - bottom - (y - minY) / (maxY - minY) * (height - top - bottom); };

  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 " << width << ' ' << height << "' width='" << width
      << "' height='" << height << "' font-family='sans-serif' font-size='12'>\n"
      << "<rect width='100%' height='100%' fill='white'/>\n<text x='" << left << "' y='22' font-size='16'>"
      << escape(title) << "</text>\n";
  svg << "<line x1='" << left << "' y1='" << height - bottom << "' x2='" << width - right << "' y2='" << height - bottom
      << "' stroke='black'/>\n<line x1='" << left << "' y1='" << top << "' x2='" << left << "' y2='" << height - bottom
      << "' stroke='black'/>\n";
  for (int t = 0; t <= 4; ++t) {
    const double x = minX + (maxX - minX) * t / 4, y = minY + (maxY - minY) * t / 4;
    svg << "<text x='" << px(x) << "' y='" << height - bottom + 16 << "' text-anchor='middle'>" << tick(x)
        << "</text>\n<text x='" << left - 6 << "' y='" << py(y) + 4 << "' text-anchor='end'>" << tick(y) << "</text>\n"
        << "<line x1='" << left << "' y1='" << py(y) << "' x2='" << width - right << "' y2='" << py(y)
        << "' stroke='#ddd'/>\n";
  }
  svg << "<text x='" << (left + width - right) / 2 << "' y='" << height - 12 << "' text-anchor='middle'>"
      << escape(xLabel) << "</text>\n<text x='16' y='" << (top + height - bottom) / 2 << "' transform='rotate(-90 16 "
      << (top + height - bottom) / 2 << ")' text-anchor='middle'>" << escape(yLabel) << "</text>\n";
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const auto& c = curves[i];
    if (c.points.empty()) continue;
    if (c.dots) {
      for (auto [x, y] : c.points)
        svg << "<circle cx='" << px(x) << "' cy='" << py(y) << "' r='2.5' fill='" << colour(static_cast<int>(i))
            << "'/>\n";
    } else {
      svg << "<polyline fill='none' stroke-width='1.6' stroke='" << colour(static_cast<int>(i)) << "' points='";
      for (std::size_t k = 0; k < c.points.size(); ++k) {
        if (k) svg << px(c.points[k].first) << ',' << py(c.points[k - 1].second) << ' ';
        svg << px(c.points[k].first) << ',' << py(c.points[k].second) << ' ';
      }
      svg << px(maxX) << ',' << py(c.points.back().second) << "'/>\n";
    }
    svg << "<text x='" << width - right + 10 << "' y='" << top + 16 * (i + 1) << "' fill='"
        << colour(static_cast<int>(i)) << "'>" << escape(c.label) << "</text>\n";
  }
  svg << "</svg>\n";
  save(path, svg.str());
}

}  // namespace ails::app

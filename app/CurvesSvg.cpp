#include "app/Svg.h"
#include "app/SvgPlot.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ails::app {

std::string curvesSvg(const std::vector<Curve>& curves, const std::string& title, const std::string& xLabel,
                      const std::string& yLabel, const CurveAxes& axes) {
  double minX = std::numeric_limits<double>::infinity(), maxX = -minX, minY = minX, maxY = -minX;
  double minPositiveX = minX;
  for (const auto& c : curves)
    for (auto [x, y] : c.points) {
      minX = std::min(minX, x), maxX = std::max(maxX, x);
      minY = std::min(minY, y), maxY = std::max(maxY, y);
      if (x > 0) minPositiveX = std::min(minPositiveX, x);
    }
  if (!std::isfinite(minX)) minX = 0, maxX = 1, minY = 0, maxY = 1;
  if (axes.yFromZero) minY = std::min(minY, 0.0), maxY = std::max(maxY, 0.0);
  const double width = 900, height = 520, left = 80, right = 210, top = 40, bottom = 56;
  Frame frame{left, top, width - left - right, height - top - bottom, {}, {}};
  if (axes.logX) {
    const double first = std::isfinite(minPositiveX) ? minPositiveX : 1;
    frame.x = logScale(first, std::max(maxX, first), left, left + frame.width, 1.15);
  } else {
    frame.x = linearScale(minX, maxX, left, left + frame.width, 0.02, 8);
  }
  frame.y = linearScale(minY, maxY, top + frame.height, top, 0.04, 6);

  std::ostringstream svg;
  svg << svgHeader(width, height) << "<text x='" << left << "' y='24' font-size='16'>" << escapeHtml(title)
      << "</text>\n";
  drawFrame(svg, frame, xLabel, yLabel);
  const auto& palette = okabeIto();
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const auto& c = curves[i];
    const std::string& colour = palette[i % palette.size()];
    if (c.points.empty()) continue;
    if (c.dots) {
      svg << "<g class='curve' fill='" << colour << "'>";
      for (auto [x, y] : c.points)
        svg << "<circle cx='" << coord(frame.x.at(x)) << "' cy='" << coord(frame.y.at(y)) << "' r='2.5'/>";
      svg << "</g>\n";
    } else {
      svg << "<polyline class='curve' fill='none' stroke-width='1.8' stroke='" << colour << "' points='";
      for (std::size_t k = 0; k < c.points.size(); ++k) {
        const std::string x = coord(frame.x.at(c.points[k].first));
        if (k) svg << x << ',' << coord(frame.y.at(c.points[k - 1].second)) << ' ';
        svg << x << ',' << coord(frame.y.at(c.points[k].second)) << ' ';
      }
      svg << "'/>\n";
    }
  }
  const int room = static_cast<int>(frame.height / 16);
  const int shown = static_cast<int>(curves.size()) <= room ? static_cast<int>(curves.size()) : room - 1;
  const double lx = left + frame.width + 16;
  svg << "<g class='legend'>\n";
  for (int i = 0; i < shown; ++i) {
    const std::string& colour = palette[i % palette.size()];
    const double y = top + 12 + 16 * i;
    svg << "<g class='legend-entry'>";
    if (curves[i].dots)
      svg << "<circle cx='" << coord(lx + 8) << "' cy='" << coord(y - 4) << "' r='3' fill='" << colour << "'/>";
    else
      svg << "<line x1='" << coord(lx) << "' y1='" << coord(y - 4) << "' x2='" << coord(lx + 16) << "' y2='"
          << coord(y - 4) << "' stroke='" << colour << "' stroke-width='2.5'/>";
    svg << "<text x='" << coord(lx + 22) << "' y='" << coord(y) << "'>" << escapeHtml(curves[i].label)
        << "</text></g>\n";
  }
  if (shown < static_cast<int>(curves.size()))
    svg << "<text x='" << coord(lx) << "' y='" << coord(top + 12 + 16 * shown) << "'>... " << curves.size() - shown
        << " more</text>\n";
  svg << "</g>\n</svg>\n";
  return svg.str();
}

void writeCurves(const std::string& path, const std::vector<Curve>& curves, const std::string& title,
                 const std::string& xLabel, const std::string& yLabel, const CurveAxes& axes) {
  saveSvg(path, curvesSvg(curves, title, xLabel, yLabel, axes));
}

}  // namespace ails::app

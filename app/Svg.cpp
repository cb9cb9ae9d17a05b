#include "app/Svg.h"

#include "app/SvgPlot.h"
#include "solver/InputError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

namespace ails::app {
namespace {

struct RouteShape {
  int number = 0;  // as in the .sol file: the non-empty routes counted from 1
  const std::vector<int>* stops = nullptr;
  int load = 0;
  double cx = 0, cy = 0;  // centroid of the customers
};

// Each route's palette index: routes whose centroids are near (the nearest few,
// and the next one around the depot) get different colours, and a colour is
// reused as late as the palette allows.
std::vector<int> colourRoutes(const std::vector<RouteShape>& routes, const solver::Instance& instance, int colours) {
  const int n = static_cast<int>(routes.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto angle = [&](int r) { return std::atan2(routes[r].cy - instance.y(0), routes[r].cx - instance.x(0)); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return angle(a) < angle(b); });
  std::vector<std::set<int>> near(n);
  const int nearest = std::min(n - 1, 6);
  for (int r = 0; r < n; ++r) {
    std::vector<std::pair<double, int>> byDistance;
    for (int s = 0; s < n; ++s)
      if (s != r) byDistance.emplace_back(std::hypot(routes[r].cx - routes[s].cx, routes[r].cy - routes[s].cy), s);
    std::partial_sort(byDistance.begin(), byDistance.begin() + nearest, byDistance.end());
    for (int k = 0; k < nearest; ++k) near[r].insert(byDistance[k].second), near[byDistance[k].second].insert(r);
  }
  for (int k = 0; n > 1 && k < n; ++k) {
    const int a = order[k], b = order[(k + 1) % n];
    near[a].insert(b), near[b].insert(a);
  }
  std::vector<int> colour(n, -1);
  int next = 0;
  for (int r : order) {
    std::vector<int> usedBy(colours, 0);
    for (int s : near[r])
      if (colour[s] >= 0) ++usedBy[colour[s]];
    int pick = -1;
    for (int k = 0; k < colours && pick < 0; ++k)
      if (usedBy[(next + k) % colours] == 0) pick = (next + k) % colours;
    if (pick < 0) pick = static_cast<int>(std::min_element(usedBy.begin(), usedBy.end()) - usedBy.begin());
    colour[r] = pick;
    next = (pick + 1) % colours;
  }
  return colour;
}

// The star of the depot, centred on (x, y).
std::string star(double x, double y, double radius) {
  std::string d = "M";
  for (int k = 0; k < 10; ++k) {
    const double r = k % 2 ? radius * 0.45 : radius, a = -M_PI / 2 + k * M_PI / 5;
    d += coord(x + r * std::cos(a)) + ',' + coord(y + r * std::sin(a)) + (k < 9 ? " L" : "Z");
  }
  return d;
}

void drawLegend(std::ostringstream& svg, const std::vector<RouteShape>& routes, const std::vector<int>& colour,
                const solver::Instance& instance, double left, double top, double height) {
  const auto& palette = tableau9();
  const double row = 14, columnWidth = 76;
  const int columns = 3, rowsPerColumn = static_cast<int>((height - 110) / row);
  const int n = static_cast<int>(routes.size());
  const int room = columns * rowsPerColumn, shown = n <= room ? n : room - columns;
  svg << "<g class='legend' font-size='11'>\n<text x='" << coord(left) << "' y='" << coord(top + 4)
      << "' font-weight='bold'>route, load (capacity " << instance.capacity() << ")</text>\n";
  for (int i = 0; i < shown; ++i) {
    const double x = left + (i / rowsPerColumn) * columnWidth, y = top + 22 + (i % rowsPerColumn) * row;
    svg << "<g class='legend-route'><line x1='" << coord(x) << "' y1='" << coord(y - 4) << "' x2='" << coord(x + 14)
        << "' y2='" << coord(y - 4) << "' stroke='" << palette[colour[i]] << "' stroke-width='3'/><text x='"
        << coord(x + 18) << "' y='" << coord(y) << "'>" << routes[i].number << "</text><text x='" << coord(x + 64)
        << "' y='" << coord(y) << "' text-anchor='end'>" << routes[i].load << "</text></g>\n";
  }
  double y = top + 22 + std::min(shown, rowsPerColumn) * row + 8;
  if (shown < n) {
    int lo = std::numeric_limits<int>::max(), hi = 0;
    for (int i = shown; i < n; ++i) lo = std::min(lo, routes[i].load), hi = std::max(hi, routes[i].load);
    svg << "<text class='legend-more' x='" << coord(left) << "' y='" << coord(y) << "'>... " << n - shown
        << " more routes, loads " << lo << "-" << hi << "</text>\n";
    y += row;
  }
  long long total = 0;
  int lo = std::numeric_limits<int>::max(), hi = 0;
  for (const auto& r : routes) total += r.load, lo = std::min(lo, r.load), hi = std::max(hi, r.load);
  char text[160];
  std::snprintf(text, sizeof text, "%d routes, %d customers", n, instance.numCustomers());
  svg << "<text x='" << coord(left) << "' y='" << coord(y + 6) << "'>" << text << "</text>\n";
  std::snprintf(text, sizeof text, "loads %d-%d, mean %.1f", n ? lo : 0, hi, n ? static_cast<double>(total) / n : 0.0);
  svg << "<text x='" << coord(left) << "' y='" << coord(y + 6 + row) << "'>" << text << "</text>\n";
  y += 24 + row;
  svg << "<path d='" << star(left + 7, y - 4, 7) << "' fill='black' stroke='white' stroke-width='1'/><text x='"
      << coord(left + 18) << "' y='" << coord(y) << "'>depot</text>\n";
  y += row + 2;
  svg << "<line x1='" << coord(left) << "' y1='" << coord(y - 4) << "' x2='" << coord(left + 14) << "' y2='"
      << coord(y - 4) << "' stroke='#8a8a8a' stroke-dasharray='3 2'/><text x='" << coord(left + 18) << "' y='"
      << coord(y) << "'>to and from the depot</text>\n</g>\n";
}

}  // namespace

std::string routeMapSvg(const solver::Instance& instance, const solver::Solution& solution, const std::string& title) {
  if (!instance.hasCoordinates()) throw solver::InputError("the instance has no coordinates to draw");
  std::vector<RouteShape> routes;
  for (const auto& route : solution.routes) {
    if (route.empty()) continue;
    RouteShape r{static_cast<int>(routes.size()) + 1, &route};
    for (int c : route) r.load += instance.demand(c), r.cx += instance.x(c), r.cy += instance.y(c);
    r.cx /= static_cast<double>(route.size()), r.cy /= static_cast<double>(route.size());
    routes.push_back(r);
  }
  const std::vector<int> colour = colourRoutes(routes, instance, static_cast<int>(tableau9().size()));

  double minX = std::numeric_limits<double>::infinity(), maxX = -minX, minY = minX, maxY = -minX;
  for (int i = 0; i < instance.numNodes(); ++i) {
    minX = std::min(minX, instance.x(i)), maxX = std::max(maxX, instance.x(i));
    minY = std::min(minY, instance.y(i)), maxY = std::max(maxY, instance.y(i));
  }
  // Equal scales on both axes, the data centred in a square.
  const double side = 760, left = 70, top = 44, width = 1110, height = top + side + 50;
  const double span = std::max({maxX - minX, maxY - minY, 1e-9}) * 1.04;
  const double midX = (minX + maxX) / 2, midY = (minY + maxY) / 2;
  const double x0 = midX - span / 2, x1 = midX + span / 2, y0 = midY - span / 2, y1 = midY + span / 2;
  const Frame frame{left,
                    top,
                    side,
                    side,
                    {x0, x1, left, left + side, false, niceTicks(x0, x1, 6)},
                    {y0, y1, top + side, top, false, niceTicks(y0, y1, 6)}};
  auto px = [&](int i) { return coord(frame.x.at(instance.x(i))); };
  auto py = [&](int i) { return coord(frame.y.at(instance.y(i))); };
  const double n = instance.numCustomers();
  const double radius = std::clamp(80 / std::sqrt(n), 0.7, 3.5), lineWidth = std::clamp(40 / std::sqrt(n), 0.5, 2.0);

  std::ostringstream svg;
  svg << svgHeader(width, height) << "<text x='" << left << "' y='26' font-size='16' xml:space='preserve'>"
      << escapeHtml(title) << "</text>\n";
  drawFrame(svg, frame, "x", "y");
  const auto& palette = tableau9();
  // Thinner the more legs meet at the depot, so that they do not hide the routes there.
  const double legWidth = std::clamp(6 / std::sqrt(static_cast<double>(routes.size())), 0.3, 0.7);
  svg << "<g class='depot-legs' fill='none' stroke='#8a8a8a' stroke-width='" << legWidth
      << "' stroke-dasharray='3 2'>\n";
  for (const auto& r : routes)
    svg << "<path d='M" << px(0) << ',' << py(0) << " L" << px(r.stops->front()) << ',' << py(r.stops->front()) << " M"
        << px(r.stops->back()) << ',' << py(r.stops->back()) << " L" << px(0) << ',' << py(0) << "'/>\n";
  svg << "</g>\n<g class='routes' fill='none' stroke-linejoin='round' stroke-width='" << coord(lineWidth) << "'>\n";
  for (std::size_t i = 0; i < routes.size(); ++i) {
    svg << "<polyline class='route' stroke='" << palette[colour[i]] << "' points='";
    for (int c : *routes[i].stops) svg << px(c) << ',' << py(c) << ' ';
    svg << "'/>\n";
  }
  svg << "</g>\n<g class='customers'>\n";
  for (std::size_t i = 0; i < routes.size(); ++i) {
    svg << "<g fill='" << palette[colour[i]] << "'>";
    for (int c : *routes[i].stops)
      svg << "<circle cx='" << px(c) << "' cy='" << py(c) << "' r='" << coord(radius) << "'/>";
    svg << "</g>\n";
  }
  svg << "</g>\n";
  if (routes.size() <= 60) {
    svg << "<g class='route-numbers' font-size='10' font-weight='bold' text-anchor='middle' stroke='white' "
           "stroke-width='3' paint-order='stroke'>\n";
    for (const auto& r : routes)
      svg << "<text x='" << coord(frame.x.at(r.cx)) << "' y='" << coord(frame.y.at(r.cy) + 3) << "'>" << r.number
          << "</text>\n";
    svg << "</g>\n";
  }
  svg << "<path class='depot' d='" << star(frame.x.at(instance.x(0)), frame.y.at(instance.y(0)), 9)
      << "' fill='black' stroke='white' stroke-width='1.2'/>\n";
  drawLegend(svg, routes, colour, instance, left + side + 28, top, side);
  svg << "</svg>\n";
  return svg.str();
}

void writeRouteMap(const std::string& path, const solver::Instance& instance, const solver::Solution& solution,
                   const std::string& title) {
  if (!instance.hasCoordinates()) throw solver::inputErrorIn(path, "the instance has no coordinates to draw");
  saveSvg(path, routeMapSvg(instance, solution, title));
}

}  // namespace ails::app

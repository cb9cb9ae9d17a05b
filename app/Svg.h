#pragma once
// Pictures written by the program itself: a route map and convergence curves.
// Each comes as SVG text (to embed, e.g. in an HTML report) or written to a file.

#include "solver/Instance.h"
#include "solver/Solution.h"

#include <string>
#include <vector>

namespace ails::app {

// The routes as PyVRP's plot_solution draws them: thin dashed grey depot legs,
// each route's customer-to-customer path in a colour of a qualitative palette
// (routes next to each other far apart in it), customers as dots, the depot a
// star, axes in the instance's coordinates and a legend of the routes' loads.
// Throws InputError when the instance has no coordinates to draw.
std::string routeMapSvg(const solver::Instance& instance, const solver::Solution& solution, const std::string& title);
void writeRouteMap(const std::string& path, const solver::Instance& instance, const solver::Solution& solution,
                   const std::string& title);

struct Curve {
  std::string label;
  std::vector<std::pair<double, double>> points;  // (x, y), x increasing
  bool dots = false;                              // points only, not a step line
};
struct CurveAxes {
  bool logX = false;       // x > 0; a point at x <= 0 is drawn at the axis' start
  bool yFromZero = false;  // the y axis shows 0 even when no point is there
};
// A step plot of each curve (the value holds until the next point), or its dots.
std::string curvesSvg(const std::vector<Curve>& curves, const std::string& title, const std::string& xLabel,
                      const std::string& yLabel, const CurveAxes& axes = {});
void writeCurves(const std::string& path, const std::vector<Curve>& curves, const std::string& title,
                 const std::string& xLabel, const std::string& yLabel, const CurveAxes& axes = {});

}  // namespace ails::app

#pragma once
// Pictures written by the program itself: a route map and convergence curves.

#include "solver/Instance.h"
#include "solver/Solution.h"

#include <string>
#include <vector>

namespace ails::app {

// Throws InputError when the instance has no coordinates to draw.
void writeRouteMap(const std::string& path, const solver::Instance& instance, const solver::Solution& solution,
                   const std::string& title);

struct Curve {
  std::string label;
  std::vector<std::pair<double, double>> points;  // (x, y), x increasing
  bool dots = false;                              // points only, not a step line
};
// A step plot of each curve (the value holds until the next point), or its dots.
void writeCurves(const std::string& path, const std::vector<Curve>& curves, const std::string& title,
                 const std::string& xLabel, const std::string& yLabel);

}  // namespace ails::app

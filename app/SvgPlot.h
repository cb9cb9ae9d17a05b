#pragma once
// What the pictures share: text escaping (app/HtmlEscape.h), axis scales with round ("nice") tick
// values, the frame with its ticks and grid, the palettes, and writing the file.

#include "app/HtmlEscape.h"

#include <sstream>
#include <string>
#include <vector>

namespace ails::app {

// A coordinate with one decimal, short enough for pictures of thousands of points.
std::string coord(double value);

// Okabe and Ito's colour-blind-safe palette, most distinct first (yellow, weak on white, last).
const std::vector<std::string>& okabeIto();
// Tableau 10 without its grey (the route map draws depot legs in grey), each colour unlike the next.
const std::vector<std::string>& tableau9();

// Round tick values within [lo, hi]: multiples of 1, 2 or 5 times a power of ten, about `target` of them.
std::vector<double> niceTicks(double lo, double hi, int target);
// Powers of ten within [lo, hi] (lo > 0), with 2 and 5 times them when that gives too few.
std::vector<double> logTicks(double lo, double hi);
// A tick value with as many decimals as the ticks' spacing needs ("0.25", "100", "0.001").
std::string tickLabel(double value, double spacing);

// Maps data values onto pixels, linearly or by their logarithm.
struct Scale {
  double lo = 0, hi = 1;    // data range shown
  double from = 0, to = 1;  // pixels lo and hi land on
  bool log = false;
  std::vector<double> ticks;
  double at(double value) const;
  std::string label(double tick) const;
};
// [lo, hi] widened by `padding` of its width each side (a degenerate range opened up), with nice ticks.
Scale linearScale(double lo, double hi, double from, double to, double padding, int targetTicks);
// [lo, hi] (lo > 0) widened by a factor `padding` each side, ticks at powers of ten.
Scale logScale(double lo, double hi, double from, double to, double padding);

// The plot area, its grid lines, tick labels and axis titles.
struct Frame {
  double left, top, width, height;
  Scale x, y;
};
void drawFrame(std::ostringstream& svg, const Frame& frame, const std::string& xLabel, const std::string& yLabel);

std::string svgHeader(double width, double height);
void saveSvg(const std::string& path, const std::string& text);

}  // namespace ails::app

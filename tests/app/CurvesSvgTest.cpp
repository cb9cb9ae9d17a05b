#include "PictureChecks.h"
#include "XmlTree.h"
#include "app/Svg.h"

#include <gtest/gtest.h>

#include <sstream>

namespace ails::app {
namespace {

// The (x, y) pixels of a polyline's points.
std::vector<std::pair<double, double>> points(const test::XmlElement& polyline) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(polyline.attribute("points"));
  for (std::string p; in >> p;) out.emplace_back(std::stod(p), std::stod(p.substr(p.find(',') + 1)));
  return out;
}

// The pixel a y tick label sits at (its baseline is 4 below).
double tickY(const test::XmlElement& svg, const std::string& label) {
  for (const auto* g : test::byClass(svg, "y-ticks"))
    for (const auto& t : g->children)
      if (t.text == label) return std::stod(t.attribute("y")) - 4;
  ADD_FAILURE() << "no y tick " << label;
  return 0;
}

const std::vector<Curve> kRuns{
    {"seed 1: 0.000 %", {{0.0009, 8.0}, {0.5, 2.0}, {10, 0.0}, {100, 0.0}}},
    {"seed 2: 0.700 %", {{0.0011, 9.0}, {50, 0.7}, {100, 0.7}}},
};

TEST(CurvesSvgTest, LogTimeFromTheFirstSolutionAndAGapAxisThatShowsZero) {
  const test::XmlElement svg =
      test::parseXml(curvesSvg(kRuns, "X <n>", "seconds (log scale)", "gap to BKS (%)", CurveAxes{true, true}));
  const auto curves = test::byClass(svg, "curve");
  ASSERT_EQ(curves.size(), 2u);
  const auto xTicks = test::textsUnder(svg, "x-ticks");
  test::expectRoundLogTicks(xTicks);
  EXPECT_EQ(xTicks.front(), "0.001");
  EXPECT_EQ(xTicks.back(), "100");
  test::expectRoundLinearTicks(test::textsUnder(svg, "y-ticks"));
  // The run that reached gap 0 is drawn down to the 0 tick, and starts at the frame's left, not before.
  EXPECT_NEAR(points(*curves[0]).back().second, tickY(svg, "0"), 0.1);
  const auto frame = test::findAll(svg, [](auto& e) { return e.name == "rect" && e.attribute("stroke") == "#555"; });
  ASSERT_EQ(frame.size(), 1u);
  const double left = std::stod(frame[0]->attribute("x"));
  for (const auto* c : curves) EXPECT_GT(points(*c).front().first, left);
  EXPECT_EQ(test::textsUnder(svg, "legend"), (std::vector<std::string>{"seed 1: 0.000 %", "seed 2: 0.700 %"}));
  EXPECT_NE(curves[0]->attribute("stroke"), curves[1]->attribute("stroke"));
}

TEST(CurvesSvgTest, LinearAxesHaveRoundTicksToo) {
  const test::XmlElement svg = test::parseXml(curvesSvg(kRuns, "t", "s", "gap", {}));
  test::expectRoundLinearTicks(test::textsUnder(svg, "x-ticks"));
  test::expectRoundLinearTicks(test::textsUnder(svg, "y-ticks"));
}

TEST(CurvesSvgTest, NoCurvesStillMakeAPicture) {
  EXPECT_NO_THROW(test::parseXml(curvesSvg({}, "empty", "x", "y", CurveAxes{true, true})));
}

}  // namespace
}  // namespace ails::app

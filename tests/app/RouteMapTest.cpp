#include "PictureChecks.h"
#include "XmlTree.h"
#include "app/Svg.h"
#include "app/SvgPlot.h"
#include "solver/InputError.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

namespace ails::app {
namespace {

solver::Instance instanceAt(const std::vector<std::pair<double, double>>& points, int capacity) {
  Eigen::Matrix<double, Eigen::Dynamic, 2> coords(static_cast<Eigen::Index>(points.size()), 2);
  std::vector<int> demand(points.size(), 1), ids(points.size());
  demand[0] = 0;
  for (std::size_t i = 0; i < points.size(); ++i) coords(i, 0) = points[i].first, coords(i, 1) = points[i].second;
  std::iota(ids.begin(), ids.end(), 1);
  return solver::Instance("drawn", capacity, demand, coords, solver::DistanceRule::EuclideanReal, {}, ids);
}

std::vector<std::string> routeColours(const test::XmlElement& svg) {
  std::vector<std::string> out;
  for (const auto* e : test::byClass(svg, "route")) out.push_back(e->attribute("stroke"));
  return out;
}

TEST(RouteMapTest, DrawsEachRouteWithItsLoadAndRoundAxes) {
  const solver::Instance& x101 = test::x101();
  solver::Random random(3);
  const solver::Solution solution = test::randomSolution(x101, 25, random);
  const test::XmlElement svg = test::parseXml(routeMapSvg(x101, solution, "X-n101-k25 <random>"));

  std::vector<int> loads;
  for (const auto& route : solution.routes)
    if (!route.empty())
      loads.push_back(std::accumulate(route.begin(), route.end(), 0, [&](int s, int c) { return s + x101.demand(c); }));
  ASSERT_EQ(test::byClass(svg, "route").size(), loads.size());
  const auto legs = test::findAll(*test::byClass(svg, "depot-legs").at(0), [](auto& e) { return e.name == "path"; });
  EXPECT_EQ(legs.size(), loads.size());
  EXPECT_EQ(test::findAll(*test::byClass(svg, "customers").at(0), [](auto& e) { return e.name == "circle"; }).size(),
            100u);
  EXPECT_EQ(test::byClass(svg, "depot").size(), 1u);

  const auto legend = test::textsUnder(svg, "legend-route");  // route number, load
  ASSERT_EQ(legend.size(), 2 * loads.size());
  for (std::size_t i = 0; i < loads.size(); ++i) {
    EXPECT_EQ(legend[2 * i], std::to_string(i + 1));
    EXPECT_EQ(legend[2 * i + 1], std::to_string(loads[i]));
  }
  test::expectRoundLinearTicks(test::textsUnder(svg, "x-ticks"));
  test::expectRoundLinearTicks(test::textsUnder(svg, "y-ticks"));
  for (const auto& c : routeColours(svg))
    EXPECT_NE(std::find(tableau9().begin(), tableau9().end(), c), tableau9().end()) << c;
}

TEST(RouteMapTest, RoutesNextToEachOtherAroundTheDepotHaveDifferentColours) {
  // 24 petals around a central depot, listed in a scrambled order.
  const int petals = 24, perPetal = 5;
  std::vector<std::pair<double, double>> points{{0, 0}};
  solver::Solution solution;
  std::vector<int> order(petals);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  for (int p : order) {
    solution.routes.emplace_back();
    for (int k = 1; k <= perPetal; ++k) {
      const double a = 2 * M_PI * (p + 0.1 * k) / petals;
      points.emplace_back(100 * k * std::cos(a), 100 * k * std::sin(a));
      solution.routes.back().push_back(static_cast<int>(points.size()) - 1);
    }
  }
  const auto colours = routeColours(test::parseXml(routeMapSvg(instanceAt(points, 10), solution, "petals")));
  ASSERT_EQ(colours.size(), static_cast<std::size_t>(petals));
  std::vector<std::string> byAngle(petals);
  for (int r = 0; r < petals; ++r) byAngle[order[r]] = colours[r];
  for (int p = 0; p < petals; ++p)
    for (int d : {1, 2}) EXPECT_NE(byAngle[p], byAngle[(p + d) % petals]) << "petals " << p << " and " << p + d;
  EXPECT_GE(std::set<std::string>(colours.begin(), colours.end()).size(), 8u);
}

TEST(RouteMapTest, ALegendOfManyRoutesStaysCompact) {
  std::vector<std::pair<double, double>> points{{500, 500}};
  solver::Solution solution;
  for (int i = 0; i < 400; ++i) {
    points.emplace_back((i * 37) % 1000, (i * 91) % 1000);
    solution.routes.push_back({i + 1});
  }
  const test::XmlElement svg = test::parseXml(routeMapSvg(instanceAt(points, 5), solution, "400 routes"));
  EXPECT_EQ(test::byClass(svg, "route").size(), 400u);
  const std::size_t shown = test::byClass(svg, "legend-route").size();
  EXPECT_GT(shown, 100u);
  EXPECT_LT(shown, 400u);
  const auto more = test::byClass(svg, "legend-more");
  ASSERT_EQ(more.size(), 1u);
  EXPECT_EQ(more[0]->text, "... " + std::to_string(400 - shown) + " more routes, loads 1-1");
}

TEST(RouteMapTest, AnInstanceWithoutCoordinatesIsAClearError) {
  const solver::Instance noCoordinates("explicit", 10, {0, 1, 1}, Eigen::Matrix<double, Eigen::Dynamic, 2>(0, 2),
                                       solver::DistanceRule::Explicit, {0, 1, 1, 1, 0, 1, 1, 1, 0}, {1, 2, 3});
  try {
    writeRouteMap("unused.svg", noCoordinates, solver::Solution{{{1, 2}}}, "t");
    FAIL() << "no error";
  } catch (const solver::InputError& e) {
    EXPECT_STREQ(e.what(), "unused.svg: the instance has no coordinates to draw");
  }
}

}  // namespace
}  // namespace ails::app

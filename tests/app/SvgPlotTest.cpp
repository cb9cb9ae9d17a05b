#include "PictureChecks.h"
#include "XmlTree.h"
#include "app/SvgPlot.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <set>

namespace ails::app {
namespace {

std::vector<std::string> labels(const Scale& s) {
  std::vector<std::string> out;
  for (double t : s.ticks) out.push_back(s.label(t));
  return out;
}

TEST(SvgPlotTest, LinearTicksAreRoundNumbersInsideTheRange) {
  EXPECT_EQ(niceTicks(0.0811, 99.2, 6), (std::vector<double>{20, 40, 60, 80}));
  const Scale gap = linearScale(1.0257, 1.4495, 500, 40, 0.05, 6);
  EXPECT_EQ(labels(gap), (std::vector<std::string>{"1.1", "1.2", "1.3", "1.4"}));
  test::expectRoundLinearTicks(labels(gap));
  EXPECT_LE(gap.lo, 1.0257 - 0.02);  // padded
  EXPECT_GE(gap.hi, 1.4495 + 0.02);
  test::expectRoundLinearTicks(labels(linearScale(-0.3, 0.7, 0, 1, 0, 5)));
  EXPECT_EQ(labels(linearScale(-0.3, 0.7, 0, 1, 0, 5)), (std::vector<std::string>{"-0.2", "0", "0.2", "0.4", "0.6"}));
}

TEST(SvgPlotTest, ADegenerateRangeIsOpenedUp) {
  const Scale s = linearScale(3, 3, 0, 100, 0, 5);
  EXPECT_LT(s.lo, 3);
  EXPECT_GT(s.hi, 3);
  test::expectRoundLinearTicks(labels(s));
}

TEST(SvgPlotTest, LogTicksArePowersOfTenOrOneTwoFiveOnAShortRange) {
  EXPECT_EQ(logTicks(0.0009, 120), (std::vector<double>{0.001, 0.01, 0.1, 1, 10, 100}));
  EXPECT_EQ(logTicks(0.5, 30), (std::vector<double>{0.5, 1, 2, 5, 10, 20}));
  const Scale time = logScale(0.0009, 99, 0, 600, 1.15);
  EXPECT_EQ(labels(time), (std::vector<std::string>{"0.001", "0.01", "0.1", "1", "10", "100"}));
  test::expectRoundLogTicks(labels(time));
  EXPECT_DOUBLE_EQ(time.at(0), time.at(time.lo));  // nothing left of the axis
  EXPECT_NEAR(time.at(1), (time.at(0.1) + time.at(10)) / 2, 1e-9);
}

TEST(SvgPlotTest, TheRoundTickCheckCatchesUnroundLabels) {
  EXPECT_NONFATAL_FAILURE(test::expectRoundLinearTicks({"0", "0.3", "0.6"}), "spacing 0.29");
  EXPECT_NONFATAL_FAILURE(test::expectRoundLogTicks({"0.001", "0.003", "0.01"}), "0.003");
}

TEST(SvgPlotTest, TextIsEscaped) {
  EXPECT_EQ(escapeHtml("a<b & 'c' \"d\">"), "a&lt;b &amp; &#39;c&#39; &quot;d&quot;&gt;");
  EXPECT_EQ(test::parseXml("<t a='" + escapeHtml("<'&'>") + "'>" + escapeHtml("x<y&z") + "</t>").text, "x<y&z");
}

TEST(SvgPlotTest, PalettesHaveDistinctColours) {
  for (const auto* palette : {&okabeIto(), &tableau9()})
    EXPECT_EQ(std::set<std::string>(palette->begin(), palette->end()).size(), palette->size());
}

TEST(SvgPlotTest, TheXmlReaderRejectsWhatIsNotWellFormed) {
  EXPECT_NO_THROW(test::parseXml("<svg a='1'><g><text>x &amp; y</text></g><!-- c --></svg>\n"));
  for (const char* bad : {"<svg><g></svg>", "<svg a=1/>", "<svg a='1' a='2'/>", "<svg>a & b</svg>", "<svg/><svg/>",
                          "<svg a='<'/>", "<svg>"})
    EXPECT_THROW(test::parseXml(bad), std::runtime_error) << bad;
}

}  // namespace
}  // namespace ails::app

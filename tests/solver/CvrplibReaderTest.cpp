#include "solver/CvrplibReader.h"
#include "solver/InputError.h"
#include "tests/solver/TestData.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ails::test {
namespace {

using namespace solver;

const char* kHeader = "NAME : tiny\nTYPE : CVRP\nDIMENSION : 4\nCAPACITY : 10\n";

std::string coordinateInstance(const std::string& weightType) {
  return std::string(kHeader) + "EDGE_WEIGHT_TYPE : " + weightType +
         "\nNODE_COORD_SECTION\n1 0 0\n2 3 4\n3 0 1.5\n4 -2 0\nDEMAND_SECTION\n1 0\n2 3\n3 4\n4 5\n"
         "DEPOT_SECTION\n1\n-1\nEOF\n";
}

// Expects an InputError whose message contains every fragment.
void expectError(const std::string& text, std::initializer_list<std::string> fragments) {
  try {
    parseCvrplib(text, "bad.vrp");
    FAIL() << "no error for:\n" << text;
  } catch (const InputError& e) {
    for (const auto& f : fragments) EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
  }
}

TEST(Reader, ReadsTheBundledXInstance) {
  const Instance& x = x101();
  EXPECT_EQ(x.name(), "X-n101-k25");
  EXPECT_EQ(x.numCustomers(), 100);
  EXPECT_EQ(x.capacity(), 206);
  EXPECT_EQ(x.minRoutes(), 25);  // ceil(sum q / Q)
  EXPECT_EQ(x.demand(1), 38);    // file node 2
  EXPECT_DOUBLE_EQ(x.dist(0, 1), std::floor(std::hypot(365 - 146, 689 - 180) + 0.5));
}

TEST(Reader, RoundsEuclideanByDefaultAndOnRequestNot) {
  const Instance rounded = parseCvrplib(coordinateInstance("EUC_2D"), "t.vrp");
  EXPECT_DOUBLE_EQ(rounded.dist(0, 1), 5.0);
  EXPECT_DOUBLE_EQ(rounded.dist(0, 2), 2.0);  // 1.5 rounds up
  const Instance real = parseCvrplib(coordinateInstance("EUC_2D"), "t.vrp", {false});
  EXPECT_DOUBLE_EQ(real.dist(0, 2), 1.5);
  const Instance ceil = parseCvrplib(coordinateInstance("CEIL_2D"), "t.vrp");
  EXPECT_DOUBLE_EQ(ceil.dist(1, 2), std::ceil(std::hypot(3, 2.5)));
}

TEST(Reader, ToleratesTabsCrlfTrailingBlanksLatin1CommentsAndNoNameKeyword) {
  std::string text =
      "Leuven-like\t\r\nCOMMENT : \t\"S\xF8rensen\"\t\r\nTYPE : \tCVRP\t\r\nDIMENSION : \t3\r\n"
      "EDGE_WEIGHT_TYPE :\tEUC_2D  \r\nCAPACITY : 5\r\nNODE_COORD_SECTION\t\t\r\n1\t0\t0\r\n2\t0\t10 \r\n"
      "3\t10\t0\r\nDEMAND_SECTION\r\n1 0\r\n2 2\r\n3 3\r\nDEPOT_SECTION\t\r\n\t1\t\r\n\t-1\t\r\nEOF\t\r\n";
  const Instance inst = parseCvrplib(text, "leuven.vrp");
  EXPECT_EQ(inst.name(), "Leuven-like");
  EXPECT_EQ(inst.numCustomers(), 2);
  EXPECT_DOUBLE_EQ(inst.dist(1, 2), std::floor(std::hypot(10, 10) + 0.5));
}

// The layout of Leuven1 (Arnold, Gendreau and Sorensen): the name alone on the first line, no NAME keyword,
// tab-separated values, trailing tabs, a Latin-1 comment.
TEST(Reader, ReadsAFileInTheLayoutOfLeuven1) {
  const Instance inst = readCvrplib(std::string(AILS_TEST_DATA_DIR) + "/AGS-tiny.vrp");
  EXPECT_EQ(inst.name(), "AGS-tiny");
  EXPECT_EQ(inst.numCustomers(), 12);
  EXPECT_EQ(inst.capacity(), 25);
  long long totalDemand = 0;
  for (int c = 1; c <= inst.numCustomers(); ++c) totalDemand += inst.demand(c);
  EXPECT_EQ(totalDemand, 24);
  EXPECT_EQ(inst.demand(12), 3);
  EXPECT_DOUBLE_EQ(inst.dist(0, 1), std::floor(std::hypot(700 - 626, 1000 - 1111) + 0.5));
}

TEST(Reader, AllExplicitFormatsGiveTheSameDistances) {
  // Distances of 4 nodes: d01=1 d02=2 d03=3 d12=4 d13=5 d23=6.
  const std::map<std::string, std::string> sections = {
      {"FULL_MATRIX", "0 1 2 3\n1 0 4 5\n2 4 0 6\n3 5 6 0"},
      {"LOWER_ROW", "1\n2 4\n3 5 6"},
      {"UPPER_ROW", "1 2 3\n4 5\n6"},
      {"LOWER_DIAG_ROW", "0\n1 0\n2 4 0\n3 5 6 0"},
      {"UPPER_DIAG_ROW", "0 1 2 3\n0 4 5\n0 6\n0"},
      // A symmetric matrix's column forms are the other triangle's row forms.
      {"UPPER_COL", "1\n2 4\n3 5 6"},
      {"LOWER_COL", "1 2 3\n4 5\n6"},
      {"UPPER_DIAG_COL", "0\n1 0\n2 4 0\n3 5 6 0"},
      {"LOWER_DIAG_COL", "0 1 2 3\n0 4 5\n0 6\n0"},
  };
  for (const auto& [format, section] : sections) {
    const std::string text = std::string(kHeader) + "EDGE_WEIGHT_TYPE : EXPLICIT\nEDGE_WEIGHT_FORMAT : " + format +
                             "\nEDGE_WEIGHT_SECTION\n" + section +
                             "\nDEMAND_SECTION\n1 0\n2 3\n3 4\n4 5\nDEPOT_SECTION\n1\n-1\nEOF\n";
    const Instance inst = parseCvrplib(text, format);
    EXPECT_DOUBLE_EQ(inst.dist(0, 3), 3) << format;
    EXPECT_DOUBLE_EQ(inst.dist(2, 1), 4) << format;
    EXPECT_DOUBLE_EQ(inst.dist(3, 2), 6) << format;
    EXPECT_DOUBLE_EQ(inst.dist(2, 2), 0) << format;
    EXPECT_FALSE(inst.hasCoordinates());
  }
}

TEST(Reader, DepotElsewhereThanNodeOneIsMovedToIndexZero) {
  std::string text = std::string(kHeader) +
                     "EDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 3 4\n3 0 1\n4 -2 0\n"
                     "DEMAND_SECTION\n1 3\n2 0\n3 4\n4 5\nDEPOT_SECTION\n2\n-1\nEOF\n";
  const Instance inst = parseCvrplib(text, "t.vrp");
  EXPECT_EQ(inst.fileId(0), 2);
  EXPECT_EQ(inst.fileId(1), 1);
  EXPECT_EQ(inst.demand(0), 0);
  EXPECT_EQ(inst.demand(1), 3);
  EXPECT_DOUBLE_EQ(inst.dist(0, 1), 5);
}

TEST(Reader, ErrorsNameTheFileAndLine) {
  const std::string tail = "DEMAND_SECTION\n1 0\n2 3\n3 4\n4 5\nDEPOT_SECTION\n1\n-1\nEOF\n";
  const std::string coords = "EDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 3 4\n3 0 1\n4 -2 0\n";
  expectError("", {"bad.vrp", "no DIMENSION"});
  expectError(std::string(kHeader) + "EDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 3 4\n3 0\n",
              {"bad.vrp:9:", "NODE_COORD_SECTION is truncated", "2 of 4"});
  expectError(std::string(kHeader) + "EDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 3 four\n",
              {"bad.vrp:8:", "y coordinate", "'four'"});
  expectError(std::string(kHeader) + "EDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n9 3 4\n",
              {"bad.vrp:8:", "node id 9 outside 1..4"});
  expectError(std::string(kHeader) + "EDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n1 3 4\n3 0 1\n4 -2 0\n",
              {"listed twice"});
  expectError(std::string(kHeader) + "DISTANCE : 100\n" + coords + tail, {"bad.vrp:5:", "DISTANCE", "does not model"});
  expectError(std::string(kHeader) + "SERVICE_TIME : 10\n" + coords + tail, {"bad.vrp:5:", "SERVICE_TIME"});
  expectError(std::string(kHeader) + coords + "TIME_WINDOW_SECTION\n1 0 10\n", {"time windows"});
  expectError(std::string(kHeader) + "EDGE_WEIGHT_TYPE : GEO\n", {"bad.vrp:5:", "GEO", "not supported"});
  expectError(std::string(kHeader) + "FOO : 1\n", {"bad.vrp:5:", "unknown keyword"});
  expectError("NAME : x\nTYPE : TSP\n", {"bad.vrp:2:", "only CVRP"});
  expectError("NAME : x\nDIMENSION : -3\n", {"bad.vrp:2:", "DIMENSION"});
  expectError("NAME : x\nDIMENSION : 4\nCAPACITY : 0\n", {"bad.vrp:3:", "CAPACITY must be a positive integer"});
  expectError(std::string(kHeader) + coords + "DEMAND_SECTION\n1 0\n2 3\n3 40\n4 5\nDEPOT_SECTION\n1\n-1\n",
              {"over the capacity"});
  expectError(std::string(kHeader) + coords + "DEMAND_SECTION\n1 0\n2 -3\n", {"bad.vrp:13:", "out of range"});
  expectError(std::string(kHeader) + coords + "DEMAND_SECTION\n1 0\n2 3\n3 4\n4 5\nDEPOT_SECTION\n1\nx\n",
              {"bad.vrp:18:", "expected a depot id or -1"});
  expectError(std::string(kHeader) + "VEHICLES : 3\n", {"bad.vrp:5:", "fleet-size limit", "does not model"});
  expectError(std::string(kHeader) + "NODE_COORD_TYPE : THREED_COORDS\n", {"bad.vrp:5:", "only TWOD_COORDS"});
  expectError(std::string(kHeader) + coords + "DURATION_SECTION\n", {"bad.vrp:", "travel durations"});
  expectError(std::string(kHeader) + coords + "DEMAND_SECTION\n1 0\n2 3\n3 4\n4 5\nDEPOT_SECTION\n1\n2\n-1\n",
              {"more than one depot"});
  expectError(std::string(kHeader) + coords + "DEMAND_SECTION\n1 0\n2 3\n3 4\n4 5\nDEPOT_SECTION\n1\n-1\n" +
                  "GARBAGE LINE HERE\n",
              {"bad.vrp:19:", "expected 'KEYWORD : value'"});
  expectError(std::string(kHeader) +
                  "EDGE_WEIGHT_TYPE : EXPLICIT\nEDGE_WEIGHT_FORMAT : FULL_MATRIX\n"
                  "EDGE_WEIGHT_SECTION\n0 1 2 3\n9 0 4 5\n2 4 0 6\n3 5 6 0\n" +
                  tail,
              {"asymmetric"});
  expectError(std::string(kHeader) +
                  "EDGE_WEIGHT_TYPE : EXPLICIT\nEDGE_WEIGHT_FORMAT : LOWER_ROW\n"
                  "EDGE_WEIGHT_SECTION\n1\n2 4\n" +
                  tail,
              {"EDGE_WEIGHT_SECTION is truncated", "3 of 6"});
  expectError(std::string(kHeader) + "EDGE_WEIGHT_TYPE : EXPLICIT\n" + tail, {"no EDGE_WEIGHT_SECTION"});
  expectError(std::string(kHeader) + "EDGE_WEIGHT_TYPE : EUC_2D\n" + tail, {"no NODE_COORD_SECTION"});
  expectError(std::string(kHeader) + "EDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 3 4\n3 0 1\n4 -2 0\n",
              {"no DEMAND_SECTION"});
  expectError("NAME : x\nDIMENSION : 4\nCAPACITY : 10\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 nan\n",
              {"bad.vrp:6:", "finite number"});
  expectError("NAME : x\nDIMENSION : 2000000\n", {"bad.vrp:2:", "out of range (2 to 100001)"});
  expectError(
      "NAME : x\nDIMENSION : 20000\nCAPACITY : 10\nEDGE_WEIGHT_TYPE : EXPLICIT\n"
      "EDGE_WEIGHT_FORMAT : FULL_MATRIX\nEDGE_WEIGHT_SECTION\n0 1\n",
      {"bad.vrp:6:", "explicit matrix of 20000 nodes is too large"});
  EXPECT_THROW(readCvrplib("/nonexistent/file.vrp"), InputError);
}

TEST(Reader, ReadsTheVrplibPackagesWaysOfWritingSections) {
  // A depot section ended by the next keyword or the end of the file, not -1; "SECTION:" headers;
  // EDGE_WEIGHT_FORMAT FUNCTION beside a coordinate rule.
  const std::string body =
      "EDGE_WEIGHT_TYPE: EUC_2D\nEDGE_WEIGHT_FORMAT: FUNCTION\nNODE_COORD_SECTION:\n1 0 0\n2 3 4\n3 0 1.5\n4 -2 0\n"
      "DEMAND_SECTION :\n1 3\n2 0\n3 4\n4 5\nDEPOT_SECTION\n2\n";
  for (const std::string& end : {"", "EOF\n"}) {
    const Instance inst = parseCvrplib(std::string(kHeader) + body + end, "t.vrp");
    EXPECT_EQ(inst.fileId(0), 2);
    EXPECT_DOUBLE_EQ(inst.dist(0, 1), 5.0);
  }
}

TEST(Reader, RandomGarbageNeverCrashes) {
  Random random(7);
  const std::string good = randomInstanceText(20, 50, 3);
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text = good;
    const int edits = 1 + random.below(4);
    for (int e = 0; e < edits; ++e) {
      const int at = random.below(static_cast<int>(text.size()));
      switch (random.below(3)) {
        case 0: text[at] = static_cast<char>(random.below(256)); break;
        case 1: text.erase(at, random.below(30)); break;
        default: text.resize(at); break;
      }
    }
    try {
      const Instance inst = parseCvrplib(text, "fuzz.vrp");
      EXPECT_GE(inst.numNodes(), 2);
    } catch (const InputError&) {
    }
  }
}

}  // namespace
}  // namespace ails::test

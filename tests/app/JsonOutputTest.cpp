// `--json` end to end: the real binaries run, their stdout parsed with
// nlohmann::json and every field of docs/json-schema.md checked.
#include "solver/SolutionIo.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace ails::test {
namespace {

using nlohmann::json;

const std::string kAils = AILS_BIN;
const std::string kDsl = AILS_DSL_BIN;
const std::string kSource = AILS_SOURCE_DIR;
const std::string kX101 = kSource + "/instances/X-n101-k25.vrp";

struct Outcome {
  int exitCode = -1;
  std::string out;
  json document;  // stdout parsed; null when it is not one JSON document
};

Outcome run(const std::string& command) {
  Outcome r;
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.document = json::parse(r.out, nullptr, false);
  if (r.document.is_discarded()) r.document = nullptr;
  return r;
}

std::string workFile(const std::string& name) {
  return (std::filesystem::path(testing::TempDir()) / ("json-output-" + name)).string();
}

std::string written(const std::string& name, const std::string& text) {
  const std::string path = workFile(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// An error document: the schema, the exit code repeated, a message, file and line (null when unknown).
void expectError(const Outcome& r, const std::string& schema, int code, const std::string& messagePart,
                 const json& file = nullptr, const json& line = nullptr) {
  SCOPED_TRACE(r.out);
  EXPECT_EQ(r.exitCode, code);
  ASSERT_TRUE(r.document.is_object());
  EXPECT_EQ(r.document.at("schema"), schema);
  const json& e = r.document.at("error");
  EXPECT_EQ(e.size(), 4u);
  EXPECT_EQ(e.at("code"), code);
  EXPECT_NE(e.at("message").get<std::string>().find(messagePart), std::string::npos);
  EXPECT_EQ(e.at("file"), file);
  EXPECT_EQ(e.at("line"), line);
}

TEST(JsonOutput, SolveSummaryAndRoutesAgree) {
  const std::string sol = workFile("x101.sol");
  const Outcome r = run(kAils + " solve " + kX101 + " --iterations 50 --seed 4 -q --json --out " + sol);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const json& d = r.document;
  ASSERT_TRUE(d.is_object()) << r.out;
  EXPECT_EQ(d.at("schema"), "ails-solution/1");
  EXPECT_FALSE(d.contains("error"));

  const json& s = d.at("summary");
  const std::set<std::string> keys = {"instance",
                                      "cost",
                                      "distance",
                                      "feasible",
                                      "routes",
                                      "customers",
                                      "load",
                                      "total_demand",
                                      "capacity",
                                      "bks",
                                      "gap_percent",
                                      "seed",
                                      "iterations",
                                      "iteration_of_best",
                                      "iterations_per_second",
                                      "seconds",
                                      "seconds_to_best",
                                      "seconds_to_first_solution",
                                      "initial_cost"};
  std::set<std::string> seen;
  for (const auto& [key, value] : s.items()) seen.insert(key);
  EXPECT_EQ(seen, keys);
  EXPECT_EQ(s.at("instance"), "X-n101-k25");
  EXPECT_EQ(s.at("feasible"), true);
  EXPECT_EQ(s.at("seed"), 4);
  EXPECT_EQ(s.at("iterations"), 50);
  EXPECT_LE(s.at("iteration_of_best").get<long long>(), 50);
  EXPECT_EQ(s.at("customers"), 100);
  EXPECT_EQ(s.at("capacity"), 206);
  EXPECT_EQ(s.at("load"), s.at("total_demand"));
  EXPECT_EQ(s.at("distance"), s.at("cost"));
  EXPECT_GE(s.at("initial_cost").get<double>(), s.at("cost").get<double>());
  EXPECT_EQ(s.at("bks"), 27591);  // instances/bks.csv
  const double cost = s.at("cost");
  EXPECT_NEAR(s.at("gap_percent").get<double>(), 100.0 * (cost - 27591) / 27591, 1e-9);
  EXPECT_GE(s.at("seconds").get<double>(), s.at("seconds_to_best").get<double>());
  EXPECT_GT(s.at("iterations_per_second").get<double>(), 0);

  // The routes add up to the summary and are the .sol's, numbered alike.
  const json& routes = d.at("routes");
  EXPECT_EQ(routes.size(), s.at("routes").get<std::size_t>());
  const solver::SolutionFile file = solver::readSolution(sol);
  ASSERT_EQ(file.solution.routes.size(), routes.size());
  double distance = 0;
  long long load = 0;
  std::set<int> customers;
  for (std::size_t k = 0; k < routes.size(); ++k) {
    const json& route = routes[k];
    EXPECT_EQ(route.size(), 5u);
    EXPECT_EQ(route.at("vehicle"), k + 1);
    EXPECT_EQ(route.at("customers").get<std::vector<int>>(), file.solution.routes[k]);
    EXPECT_EQ(route.at("cost"), route.at("distance"));
    EXPECT_LE(route.at("load").get<int>(), 206);
    distance += route.at("distance").get<double>();
    load += route.at("load").get<long long>();
    for (int c : route.at("customers")) EXPECT_TRUE(customers.insert(c).second) << "customer " << c << " twice";
  }
  EXPECT_NEAR(distance, cost, 1e-6 * cost);
  EXPECT_EQ(*file.cost, cost);
  EXPECT_EQ(load, s.at("load").get<long long>());
  EXPECT_EQ(customers.size(), 100u);

  ASSERT_EQ(d.at("ruins").size(), 2u);  // the built-ins, concentric and sequential
  for (const json& ruin : d.at("ruins")) {
    EXPECT_EQ(ruin.size(), 8u);
    EXPECT_EQ(ruin.at("faulted_calls"), 0);
  }
  long long uses = d.at("ruins")[0].at("uses").get<long long>() + d.at("ruins")[1].at("uses").get<long long>();
  EXPECT_EQ(uses, 50);
  EXPECT_EQ(d.at("moves").size(), 7u);
}

TEST(JsonOutput, SolveFailuresAreErrorDocumentsWithTheExitCode) {
  const std::string schema = "ails-solution/1";
  expectError(run(kAils + " solve " + workFile("missing.vrp") + " --json"), schema, 2, "File does not exist");
  expectError(run(kAils + " solve " + kX101 + " --json --bogus"), schema, 2, "--bogus");
  expectError(run(kAils + " solve " + kX101 + " --json --seed -1"), schema, 2, "--seed: '-1'");
  const std::string badVrp = written("bad.vrp", "NAME : bad\nTYPE : CVRP\nDIMENSION : 3\nDISTANCE : 9\n");
  expectError(run(kAils + " solve " + badVrp + " --json"), schema, 2, "does not model", badVrp, 4);
  const std::string noDemand = written("no-demand.vrp", "NAME : x\nDIMENSION : 3\nCAPACITY : 5\nEOF\n");
  expectError(run(kAils + " solve " + noDemand + " --json"), schema, 2, "no EDGE_WEIGHT_TYPE", noDemand);
  const std::string badRh = kSource + "/tests/dsl/golden/e_unknown_name.rh";
  expectError(run(kAils + " solve " + kX101 + " --json --iterations 5 --ruin " + badRh), schema, 2,
              "unknown name 'radus'", badRh, 4);
  // Without --json a failure prints nothing on stdout.
  EXPECT_EQ(run(kAils + " solve " + badVrp).out, "");
}

TEST(JsonOutput, AnOutputFileThatCannotBeWrittenKeepsTheSolutionInTheDocument) {
  const std::string out = workFile("no-such-folder") + "/x.sol";
  const Outcome r = run(kAils + " solve " + kX101 + " --iterations 5 -q --json --out " + out);
  EXPECT_EQ(r.exitCode, 2);
  ASSERT_TRUE(r.document.is_object()) << r.out;
  EXPECT_EQ(r.document.at("summary").at("feasible"), true);
  EXPECT_EQ(r.document.at("error").at("code"), 2);
  EXPECT_EQ(r.document.at("error").at("file"), out);
}

TEST(JsonOutput, CheckSolutionVerdicts) {
  const std::string data = kSource + "/tests/solver/data/";
  const Outcome valid =
      run(kAils + " check-solution " + data + "vrplib-style.vrp " + data + "vrplib-cost-colon.sol --json");
  EXPECT_EQ(valid.exitCode, 0);
  const json& v = valid.document;
  ASSERT_TRUE(v.is_object()) << valid.out;
  EXPECT_EQ(v.size(), 9u);
  EXPECT_EQ(v.at("schema"), "ails-check/1");
  EXPECT_EQ(v.at("instance"), "vrplib-style");
  EXPECT_EQ(v.at("solution"), data + "vrplib-cost-colon.sol");
  EXPECT_EQ(v.at("valid"), true);
  EXPECT_EQ(v.at("cost"), 40);
  EXPECT_EQ(v.at("stated_cost"), 40);
  EXPECT_EQ(v.at("routes"), 2);
  EXPECT_EQ(v.at("violations"), json::array());
  EXPECT_EQ(v.at("ignored_keys"), (json{"Time", "Vehicles"}));

  const std::string wrong = written("wrong.sol", "Route #1: 1 2 3 4\n");
  const Outcome invalid = run(kAils + " check-solution " + data + "vrplib-style.vrp " + wrong + " --json");
  EXPECT_EQ(invalid.exitCode, 1);
  ASSERT_TRUE(invalid.document.is_object()) << invalid.out;
  EXPECT_EQ(invalid.document.at("valid"), false);
  EXPECT_EQ(invalid.document.at("stated_cost"), nullptr);
  EXPECT_EQ(invalid.document.at("violations").size(), 1u);  // load 15 over 10

  const std::string malformed = written("malformed.sol", "Route #1: 1 x\n");
  expectError(run(kAils + " check-solution " + data + "vrplib-style.vrp " + malformed + " --json"), "ails-check/1", 2,
              "expected a customer number", malformed, 1);
}

TEST(JsonOutput, DslRunDocumentAndError) {
  const Outcome ok = run(kDsl + " run " + kSource + "/heuristics/en.rh --instance " + kX101 + " --json");
  EXPECT_EQ(ok.exitCode, 0);
  ASSERT_TRUE(ok.document.is_object()) << ok.out;
  EXPECT_EQ(ok.document.at("schema"), "ails-dsl-run/1");
  EXPECT_EQ(ok.document.at("selection").size(), 30u);
  const std::string badRh = kSource + "/tests/dsl/golden/e_unknown_name.rh";
  expectError(run(kDsl + " run " + badRh + " --instance " + kX101 + " --json"), "ails-dsl-run/1", 2,
              "unknown name 'radus'", badRh, 4);
  expectError(run(kDsl + " run " + badRh + " --json --omega 0"), "ails-dsl-run/1", 2, "--omega");
}

}  // namespace
}  // namespace ails::test

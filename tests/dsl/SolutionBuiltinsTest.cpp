// What the built-ins of issue 13 compute (trigonometry, random_unselected,
// position, route arrays, route centroids, fill) and what the work-sized ones
// charge, on both back ends. A program states its expectation by faulting
// (customer(-1) is R3) when a value is wrong, so that status Ok is the check.

#include "dsl/Runtime.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ails::test {
namespace {

using namespace dsl;

std::vector<loader::Backend> backends() {
  std::vector<loader::Backend> all{loader::Backend::Interpreter};
  if (loader::jitAvailable()) all.push_back(loader::Backend::Jit);
  return all;
}

const solver::StartingState& x101() {
  static const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  return state;
}

std::shared_ptr<const CheckedProgram> compiled(const std::string& source) {
  std::string errors;
  auto program = compileText(source, &errors);
  if (!program) ADD_FAILURE() << errors << source;
  return program;
}

void expectOkOnBothBackEnds(const std::string& source, int omega = 10) {
  const auto program = compiled(source);
  ASSERT_TRUE(program);
  for (const auto backend : backends()) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const RunRecord r = runOn(program, backend, x101(), omega, seed, 10'000'000);
      EXPECT_EQ(r.status, RuntimeStatus::Ok) << describe(r) << "\n" << source;
    }
  }
}

TEST(SolutionBuiltinsTest, TrigonometryIsLibmAndPiIsPi) {
  expectOkOnBothBackEnds(
      "ruin trig() {\n"
      "    let a = random_float() * 7.0 - 3.5\n"
      "    if abs(sin(a) * sin(a) + cos(a) * cos(a) - 1.0) > 0.000000000001 { customer(-1) }\n"
      "    if abs(tan(a) - sin(a) / cos(a)) > 0.000000001 { customer(-1) }\n"
      "    if pi() != atan2(0.0, -1.0) or sin(0.0) != 0.0 or cos(0.0) != 1.0 { customer(-1) }\n"
      "}\n");
  EXPECT_EQ(kPi, std::atan2(0.0, -1.0));
}

TEST(SolutionBuiltinsTest, RandomUnselectedNeverGivesASelectedCustomerAndTheDepotWhenNoneIsLeft) {
  // omega = n: the loop selects every customer (each call gives a new one), then the depot comes.
  expectOkOnBothBackEnds(
      "ruin all() {\n"
      "    while count() < num_customers() {\n"
      "        let c = random_unselected()\n"
      "        if is_depot(c) or selected(c) { customer(-1) }\n"
      "        select(c)\n"
      "    }\n"
      "    if not is_depot(random_unselected()) or select(random_unselected()) { customer(-1) }\n"
      "}\n",
      100);
}

TEST(SolutionBuiltinsTest, RandomUnselectedIsUniformOverTheUnselected) {
  // With customers 1..50 selected, 20,000 draws over the other 50: each is
  // expected 400 times; the fallback scan is taken half the time per draw^4.
  const auto program = compiled(
      "ruin spread() {\n"
      "    let hits = array(0)\n"
      "    for c in customers() { if int(c) <= 50 { select(c) } }\n"
      "    for i in range(0, 20000) { hits[random_unselected()] += 1 }\n"
      "    for c in customers() {\n"
      "        if (int(c) <= 50 and hits[c] != 0) or (int(c) > 50 and (hits[c] < 300 or hits[c] > 500)) {\n"
      "            customer(-1)\n"
      "        }\n"
      "    }\n"
      "}\n");
  ASSERT_TRUE(program);
  for (const auto backend : backends()) {
    const RunRecord r = runOn(program, backend, x101(), 100, 3, 100'000'000);
    EXPECT_EQ(r.status, RuntimeStatus::Ok) << describe(r);
  }
}

TEST(SolutionBuiltinsTest, PositionIsThePlaceInTheRoute) {
  expectOkOnBothBackEnds(
      "ruin places() {\n"
      "    for i in range(0, num_routes()) {\n"
      "        let expected = 0\n"
      "        for c in route_customers(route(i)) {\n"
      "            if position(c) != expected { customer(-1) }\n"
      "            expected += 1\n"
      "        }\n"
      "    }\n"
      "}\n");
}

TEST(SolutionBuiltinsTest, RouteArraysHaveOneElementPerRoute) {
  expectOkOnBothBackEnds(
      "ruin per_route() {\n"
      "    let sizes = route_array(0)\n"
      "    let seen = route_array(false)\n"
      "    for c in customers() {\n"
      "        sizes[route_of(c)] += 1\n"
      "        seen[route_of(c)] = true\n"
      "    }\n"
      "    for i in range(0, num_routes()) {\n"
      "        if sizes[i] != route_size(route(i)) or seen[route(i)] != (route_size(route(i)) > 0) { customer(-1) }\n"
      "    }\n"
      "}\n");
  const auto outside = compiled("ruin outside() {\n    let a = route_array(1.5)\n    let v = a[num_routes()]\n}\n");
  const auto below = compiled("ruin below() {\n    let a = route_array(1)\n    a[-1] = 2\n}\n");
  ASSERT_TRUE(outside && below);
  for (const auto backend : backends()) {
    EXPECT_EQ(runOn(outside, backend, x101(), 10, 1, 1000).status, RuntimeStatus::IndexOutOfRange);
    EXPECT_EQ(runOn(below, backend, x101(), 10, 1, 1000).status, RuntimeStatus::IndexOutOfRange);
  }
}

TEST(SolutionBuiltinsTest, RouteCentroidsAreTheMeansOfTheRoutesCoordinates) {
  expectOkOnBothBackEnds(
      "ruin centroids() {\n"
      "    for i in range(0, num_routes()) {\n"
      "        let r = route(i)\n"
      "        let sx = 0.0\n"
      "        let sy = 0.0\n"
      "        for c in route_customers(r) {\n"
      "            sx += x(c)\n"
      "            sy += y(c)\n"
      "        }\n"
      "        let n = max(1, route_size(r))\n"
      "        if abs(route_centroid_x(r) - sx / float(n)) > 0.000001 { customer(-1) }\n"
      "        if abs(route_centroid_y(r) - sy / float(n)) > 0.000001 { customer(-1) }\n"
      "    }\n"
      "}\n");
}

TEST(SolutionBuiltinsTest, FillSetsEveryElement) {
  expectOkOnBothBackEnds(
      "ruin refill() {\n"
      "    let a = array(1.0)\n"
      "    let b = route_array(true)\n"
      "    a[5] = 3.0\n"
      "    fill(a, 2)\n"
      "    fill(b, false)\n"
      "    for i in range(0, num_customers() + 1) { if a[i] != 2.0 { customer(-1) } }\n"
      "    for i in range(0, num_routes()) { if b[i] { customer(-1) } }\n"
      "}\n");
}

// Code outside loops is otherwise free, so the fuel used is the built-in's own charge.
std::int64_t fuelOf(const std::string& body, loader::Backend backend, std::int64_t fuel = 1'000'000) {
  const auto program = compiled("ruin charge() {\n" + body + "}\n");
  if (!program) return -1;
  const RunRecord r = runOn(program, backend, x101(), 100, 1, fuel);
  EXPECT_EQ(r.status, RuntimeStatus::Ok) << describe(r) << body;
  return r.fuelUsed;
}

TEST(SolutionBuiltinsTest, WorkSizedBuiltinsChargeTheirWork) {
  const std::int64_t nodes = x101().instance.numNodes();
  const std::int64_t customers = x101().instance.numCustomers();
  const std::int64_t routes = x101().solution.numRoutes();
  for (const auto backend : backends()) {
    EXPECT_EQ(fuelOf("    let a = array(0)\n    fill(a, 1)\n", backend), 1 + nodes / 8);
    EXPECT_EQ(fuelOf("    let a = route_array(0)\n    fill(a, 1)\n", backend), 1 + routes / 8);
    // Once per call, however many centroids are read.
    EXPECT_EQ(fuelOf("    let r = random_route()\n    let v = route_centroid_x(r) + route_centroid_y(r)\n"
                     "    let w = route_centroid_x(route(0))\n",
                     backend),
              1 + customers / 2);
    // No selection: the first draw is unselected, no scan.
    EXPECT_EQ(fuelOf("    select(random_unselected())\n", backend), 0);
  }
}

TEST(SolutionBuiltinsTest, RandomUnselectedChargesItsScanOnlyWhenItScans) {
  // Every customer but 7 selected (in straight-line code, which is free):
  // four draws all miss 7 with probability 0.96, and the scan finds it.
  std::string body;
  for (int c = 1; c <= x101().instance.numCustomers(); ++c)
    if (c != 7) body += "    select(customer(" + std::to_string(c) + "))\n";
  body += "    if random_unselected() != customer(7) { customer(-1) }\n";
  const auto program = compiled("ruin last_one() {\n" + body + "}\n");
  ASSERT_TRUE(program);
  const std::int64_t scan = 1 + x101().instance.numCustomers() / 4;
  for (const auto backend : backends()) {
    int scans = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const RunRecord r = runOn(program, backend, x101(), 100, seed, 1000);
      EXPECT_EQ(r.status, RuntimeStatus::Ok) << describe(r);
      EXPECT_TRUE(r.fuelUsed == 0 || r.fuelUsed == scan) << r.fuelUsed;
      scans += r.fuelUsed == scan;
    }
    EXPECT_GE(scans, 5);
    // Too little fuel for the scan: R1 at the call, whenever the call scans.
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const bool scanned = runOn(program, backend, x101(), 100, seed, 1000).fuelUsed == scan;
      const RunRecord starved = runOn(program, backend, x101(), 100, seed, scan - 1);
      EXPECT_EQ(starved.status, scanned ? RuntimeStatus::FuelExhausted : RuntimeStatus::Ok);
    }
  }
}

TEST(SolutionBuiltinsTest, RunningOutOfFuelInAChargedBuiltinIsR1AtItsCall) {
  const auto program = compiled(
      "ruin refill() {\n"
      "    let a = array(0)\n"
      "    select(customer(4))\n"
      "    fill(a, 1)\n"
      "    select(customer(5))\n"
      "}\n");
  ASSERT_TRUE(program);
  const std::int64_t cost = 1 + x101().instance.numNodes() / 8;
  for (const auto backend : backends()) {
    const RunRecord enough = runOn(program, backend, x101(), 10, 1, cost);
    EXPECT_EQ(enough.status, RuntimeStatus::Ok);
    EXPECT_EQ(enough.selection, (std::vector<int>{4, 5}));
    const RunRecord shortOfOne = runOn(program, backend, x101(), 10, 1, cost - 1);
    EXPECT_EQ(shortOfOne.status, RuntimeStatus::FuelExhausted);
    EXPECT_EQ(program->file.locate(program->program.sites[shortOfOne.site].begin).line, 4) << "at the fill";
    EXPECT_EQ(shortOfOne.fuelUsed, cost - 1) << "out of fuel leaves none";
    EXPECT_EQ(shortOfOne.selection, (std::vector<int>{4}));
  }
}

}  // namespace
}  // namespace ails::test

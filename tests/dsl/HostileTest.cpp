// Untrusted programs: each ends in a diagnostic or a runtime status, never a
// crash, a hang or an exception.

#include "dsl/Builtins.h"
#include "dsl/Parser.h"
#include "dsl/Verifier.h"
#include "solver/Random.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace dsl;

std::string errorsOf(const std::string& text) {
  std::string errors;
  EXPECT_EQ(compileText(text, &errors), nullptr) << "accepted: " << text.substr(0, 200);
  return errors;
}

void expectError(const std::string& text, const std::string& code) {
  const std::string errors = errorsOf(text);
  EXPECT_NE(errors.find("error[" + code + "]"), std::string::npos) << errors << "\nfor: " << text.substr(0, 200);
}

std::vector<loader::Backend> backends() {
  std::vector<loader::Backend> all{loader::Backend::Interpreter};
  if (loader::jitAvailable()) all.push_back(loader::Backend::Jit);
  return all;
}

void expectStatus(const std::string& body, RuntimeStatus status, std::int64_t fuel = 100'000) {
  static const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  std::string errors;
  const auto program = compileText("ruin hostile() {\n" + body + "\n}\n", &errors);
  ASSERT_TRUE(program) << errors;
  for (const auto backend : backends()) {
    const RunRecord r = runOn(program, backend, state, 10, 1, fuel);
    EXPECT_EQ(r.status, status) << body << "\n" << describe(r);
    EXPECT_LE(r.fuelUsed, fuel);
  }
}

TEST(HostileTest, EndlessAndRunawayLoopsRunOutOfFuel) {
  expectStatus("while true { }", RuntimeStatus::FuelExhausted);
  expectStatus("while true { continue }", RuntimeStatus::FuelExhausted);
  expectStatus("while not selected(depot()) { select(random_customer()) }", RuntimeStatus::FuelExhausted);
  expectStatus("for a in customers() { for b in customers() { for c in customers() { let d = dist(a, c) } } }",
               RuntimeStatus::FuelExhausted);
  expectStatus("for i in range(0, 9223372036854775807) { }", RuntimeStatus::FuelExhausted);
  expectStatus("for i in range(-9223372036854775808, 9223372036854775807) { }", RuntimeStatus::FuelExhausted, 1);
}

TEST(HostileTest, OutOfRangeValuesAreStatuses) {
  expectStatus("let a = array(0)\nlet x = a[9223372036854775807]", RuntimeStatus::IndexOutOfRange);
  expectStatus("let a = array(0.0)\na[-9223372036854775808] = 1.0", RuntimeStatus::IndexOutOfRange);
  expectStatus("let a = array(true)\nlet x = a[num_customers() + 1]", RuntimeStatus::IndexOutOfRange);
  expectStatus("select(customer(-1))", RuntimeStatus::BadCustomer);
  expectStatus("select(customer(9223372036854775807))", RuntimeStatus::BadCustomer);
  expectStatus("let r = route(num_routes())", RuntimeStatus::BadRoute);
  expectStatus("let r = route_of(depot())", RuntimeStatus::DepotHasNoRoute);
  expectStatus("let p = prev(customer(0))", RuntimeStatus::DepotHasNoRoute);
  expectStatus("let x = random_int(9223372036854775807, -9223372036854775808)", RuntimeStatus::EmptyRandomRange);
  expectStatus("let c = neighbour(depot(), -1)", RuntimeStatus::BadNeighbourIndex);
  expectStatus("while true { offer(random_customer(), 0.0) }", RuntimeStatus::PoolFull);
  // Defined results, not faults.
  expectStatus("let x = random_int(-9223372036854775808, 9223372036854775807)", RuntimeStatus::Ok);
  expectStatus("let x = -9223372036854775808 / -1 + 9223372036854775807 * 9223372036854775807", RuntimeStatus::Ok);
  expectStatus("let x = int(0.0 / 0.0) + int(-1.0e300) + int(1.0e300)", RuntimeStatus::Ok);
  expectStatus("let k = select_best(-5) + select_best(9223372036854775807)", RuntimeStatus::Ok);
}

TEST(HostileTest, DeepNestingIsADiagnosticNotAStackOverflow) {
  expectError("ruin x() { let y = " + std::string(100000, '(') + "1" + std::string(100000, ')') + " }", "E202");
  expectError("ruin x() { let y = " + std::string(100000, '-') + "1 }", "E202");
  expectError(
      "ruin x() { let y = not " +
          [] {
            std::string s;
            for (int i = 0; i < 50000; ++i) s += "not ";
            return s;
          }() +
          "true }",
      "E202");
  std::string ifs = "ruin x() {";
  for (int i = 0; i < 20000; ++i) ifs += " if true {";
  expectError(ifs, "E202");
  std::string elseIfs = "ruin x() { if true { }";
  for (int i = 0; i < 5000; ++i) elseIfs += " else if true { }";
  expectError(elseIfs + " }", "E202");
  std::string sum = "ruin x() { let y = 1";
  for (int i = 0; i < 30000; ++i) sum += " + 1";
  expectError(sum + " }", "E202");
  std::string calls = "ruin x() { let y = ";
  for (int i = 0; i < 30000; ++i) calls += "abs(";
  expectError(calls + "1" + std::string(30000, ')') + " }", "E202");
}

// The deepest recursion both back ends can be asked for: helpers called as
// deep as the limit allows, each with blocks nested almost as deep as allowed.
TEST(HostileTest, HelpersAtTheirDepthLimitWithDeepBlocksRun) {
  static const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  std::string text;
  for (int h = 0; h < kMaxHelperDepth; ++h) {
    text += "fn h" + std::to_string(h) + "(c: customer) -> int {\n";
    for (int depth = 0; depth < kMaxBlockDepth - 2; ++depth) text += "if not is_depot(c) {\n";
    text += h == 0 ? "select(c)\n" : "let x = h" + std::to_string(h - 1) + "(next(c))\n";
    text += std::string(kMaxBlockDepth - 2, '}') + "\nreturn count()\n}\n";
  }
  text += "ruin deep() {\n    let n = h" + std::to_string(kMaxHelperDepth - 1) + "(random_customer())\n}\n";
  std::string errors;
  const auto program = compileText(text, &errors);
  ASSERT_TRUE(program) << errors;
  for (const auto backend : backends()) {
    const RunRecord r = runOn(program, backend, state, 10, 1, 100'000);
    EXPECT_EQ(r.status, RuntimeStatus::Ok) << describe(r);
  }
}

TEST(HostileTest, SizeLimitsAreDiagnostics) {
  expectError("ruin x() {\n" + std::string(300 * 1024, ' ') + "}", "E101");
  std::string many = "ruin x() {\nlet v = 0\n";
  for (int i = 0; i < 21000; ++i) many += "v = 1\n";
  expectError(many + "}", "E403");
  expectError("ruin x() { let " + std::string(100, 'a') + " = 1 }", "E105");
  expectError("ruin x() { let y = " + std::string(500, '7') + " }", "E104");
  expectError("ruin x() { let y = 1" + std::string(500, '0') + ".0 }", "E104");
  std::string lets = "ruin x() {\n";
  for (int i = 0; i < 1100; ++i) lets += "let v" + std::to_string(i) + " = 0\n";
  expectError(lets + "}", "E404");
}

TEST(HostileTest, BadBytesAreDiagnostics) {
  expectError("ruin x() { \xff }", "E102");
  expectError("ruin x() { # comment \xc0\x80 overlong\n }", "E102");
  expectError("ruin x() { # surrogate \xed\xa0\x80\n }", "E102");
  expectError("ruin x() { \xe2\x82 }", "E102");
  expectError(std::string("ruin x() { \0 }", 14), "E103");
  expectError("ruin x() { \x1b[2J }", "E103");
  expectError("ruin x() { let s = \"text\" }", "E103");
  // Valid UTF-8 is fine in comments.
  std::string errors;
  EXPECT_NE(compileText("# ruine exp\xc3\xa9rimentale \xe2\x9c\x93\nruin x() { }", &errors), nullptr) << errors;
}

TEST(HostileTest, EveryBuiltInMisusedIsADiagnostic) {
  int cases = 0;
  for (const auto& b : builtins()) {
    std::string tooMany;
    for (std::size_t i = 0; i <= b.params.size(); ++i) tooMany += (i ? ", " : "") + std::string("1");
    expectError("ruin x() { let v = " + std::string(b.name) + "(" + tooMany + ") }", "E303");
    ++cases;
    // A value of the wrong kind in each position: a route where nothing takes a route.
    for (std::size_t i = 0; i < b.params.size(); ++i) {
      if (b.params[i].kind == ParamKind::Scalar) continue;  // int(x) takes routes
      std::string args;
      for (std::size_t j = 0; j < b.params.size(); ++j)
        args += (j ? ", " : "") + std::string(j == i ? "random_route()" : "0");
      if (b.params[i].type == Type::Route) args.replace(args.find("random_route()"), 14, "true");
      expectError("ruin x() { let v = " + std::string(b.name) + "(" + args + ") }", "E304");
      ++cases;
    }
  }
  for (const auto& l : loopSources()) {
    expectError("ruin x() { for c in " + std::string(l.name) + "(1, 2, 3) { } }", "E303");
    expectError("ruin x() { let v = " + std::string(l.name) + "() }", "E302");
    cases += 2;
  }
  EXPECT_GT(cases, 80);
}

TEST(HostileTest, RandomBytesNeverCrashTheFrontEnd) {
  solver::Random random(42);
  const std::string alphabet = "ruin(){}[]<>=+-*/%,:;#\n \t0123456789.eabcxyz_letifwhileforinnotandor\xff\xc3";
  const std::string seedProgram =
      "ruin x(a: float = 1.0) { for c in customers() { if dist(c, depot()) < a { select(c) } } }";
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = seedProgram;
    const int edits = 1 + random.below(6);
    for (int e = 0; e < edits; ++e) {
      const int at = random.below(static_cast<int>(text.size()) + 1);
      switch (random.below(3)) {
        case 0: text.insert(text.begin() + at, alphabet[random.below(static_cast<int>(alphabet.size()))]); break;
        case 1:
          if (at < static_cast<int>(text.size())) text.erase(at, 1);
          break;
        default:
          if (at < static_cast<int>(text.size())) text[at] = static_cast<char>(random.below(256));
          break;
      }
    }
    std::string errors;
    const auto program = compileText(text, &errors);
    if (!program) {
      EXPECT_FALSE(errors.empty()) << text;
    }
  }
}

}  // namespace
}  // namespace ails::test

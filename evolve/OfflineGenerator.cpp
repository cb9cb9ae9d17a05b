#include "evolve/OfflineGenerator.h"

#include "dsl/AstClone.h"
#include "dsl/Formatter.h"
#include "dsl/Parser.h"
#include "evolve/AstTools.h"
#include "solver/Random.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

namespace ails::evolve {
namespace {

using dsl::Expr;
using dsl::ExprPtr;
using dsl::Stmt;
using dsl::TokenKind;
using dsl::Type;

std::string number(double v) {
  std::ostringstream out;
  out.precision(4);
  out << v;
  std::string s = out.str();
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

// Builds expression text of a requested type from the variables in scope and
// the features a ruin heuristic reasons with (distances, demands, loads,
// removal savings, angles, randomness).
class ExprSampler {
 public:
  ExprSampler(solver::Random& random, const std::vector<ScopedVar>& scope) : random_(random), scope_(scope) {}

  std::string of(Type type, int depth = 0) {
    switch (type) {
      case Type::Float: return floatExpr(depth);
      case Type::Int: return intExpr(depth);
      case Type::Bool: return boolExpr(depth);
      case Type::Customer: return customer();
      case Type::Route: return route();
      default: return {};
    }
  }

  // A score for customer `c` relative to `centre`.
  std::string score(const std::string& c, const std::string& centre, int depth = 0) {
    if (depth >= 2 || chance(35)) return feature(c, centre);
    const int r = random_.below(100);
    if (r < 30) return "(" + score(c, centre, depth + 1) + " + " + weight() + " * " + score(c, centre, depth + 1) + ")";
    if (r < 45) return "(" + score(c, centre, depth + 1) + " - " + score(c, centre, depth + 1) + ")";
    if (r < 60) return score(c, centre, depth + 1) + " * " + score(c, centre, depth + 1);
    if (r < 70) return score(c, centre, depth + 1) + " / (1.0 + " + score(c, centre, depth + 1) + ")";
    if (r < 78) return "exp(-" + score(c, centre, depth + 1) + " / " + positive() + ")";
    if (r < 86) return "log(1.0 + abs(" + score(c, centre, depth + 1) + "))";
    if (r < 93) return "-" + score(c, centre, depth + 1);
    return std::string(chance(50) ? "min(" : "max(") + score(c, centre, depth + 1) + ", " +
           score(c, centre, depth + 1) + ")";
  }

  std::string feature(const std::string& c, const std::string& centre) {
    switch (random_.below(12)) {
      case 0:
      case 1: return "dist(" + c + ", " + centre + ")";
      case 2: return "dist(" + c + ", depot())";
      case 3: return "demand(" + c + ")";
      case 4: return "route_load(route_of(" + c + ")) / capacity()";
      case 5: return "float(route_size(route_of(" + c + ")))";
      case 6:
      case 7:
        return "(dist(prev(" + c + "), " + c + ") + dist(" + c + ", next(" + c + ")) - dist(prev(" + c + "), next(" +
               c + ")))";
      case 8: return "random_float() * " + positive();
      case 9:
        return "abs(atan2(y(" + c + ") - y(depot()), x(" + c + ") - x(depot())) - atan2(y(" + centre +
               ") - y(depot()), x(" + centre + ") - x(depot())))";
      case 10: return "dist(" + c + ", next(" + c + "))";
      default: return "float(count())";
    }
  }

  std::string weight() { return number(std::round((random_.uniform() * 4.0 - 1.0) * 100) / 100); }
  std::string positive() { return number(std::round(std::exp(random_.uniform() * 6.0 - 1.0) * 100) / 100); }
  bool chance(int percent) { return random_.below(100) < percent; }

 private:
  const ScopedVar* pick(Type type) {
    std::vector<const ScopedVar*> options;
    for (const auto& v : scope_)
      if (v.type == type) options.push_back(&v);
    if (options.empty()) return nullptr;
    return options[random_.below(static_cast<int>(options.size()))];
  }

  std::string customer() {
    if (const ScopedVar* v = pick(Type::Customer); v && chance(80)) {
      if (chance(15)) return "neighbour(" + v->name + ", random_int(0, min(9, num_neighbours() - 1)))";
      return v->name;
    }
    return "random_customer()";
  }

  std::string route() {
    if (const ScopedVar* v = pick(Type::Route); v && chance(50)) return v->name;
    if (const ScopedVar* c = pick(Type::Customer); c && chance(80)) return "route_of(" + c->name + ")";
    return "random_route()";
  }

  std::string floatExpr(int depth) {
    if (const ScopedVar* v = pick(Type::Float); v && chance(30)) return v->name;
    if (depth >= 2 || chance(30)) {
      const ScopedVar* c = pick(Type::Customer);
      const ScopedVar* d = pick(Type::Customer);
      if (c && d && chance(70)) return feature(c->name, d->name);
      return chance(50) ? positive() : "avg_route_size()";
    }
    const int r = random_.below(100);
    if (r < 40) return "(" + floatExpr(depth + 1) + (chance(50) ? " + " : " - ") + floatExpr(depth + 1) + ")";
    if (r < 70) return floatExpr(depth + 1) + " * " + positive();
    if (r < 85) return floatExpr(depth + 1) + " / " + positive();
    return std::string(chance(50) ? "min(" : "max(") + floatExpr(depth + 1) + ", " + floatExpr(depth + 1) + ")";
  }

  std::string intExpr(int depth) {
    if (const ScopedVar* v = pick(Type::Int); v && chance(50)) {
      if (depth >= 1 || chance(50)) return v->name;
      return "(" + v->name + (chance(50) ? " + " : " - ") + std::to_string(1 + random_.below(5)) + ")";
    }
    switch (random_.below(6)) {
      case 0: return "count()";
      case 1: return "omega";
      case 2: return "int(avg_route_size())";
      case 3: return "random_int(1, " + std::to_string(2 + random_.below(15)) + ")";
      case 4: return "(omega / " + std::to_string(2 + random_.below(6)) + " + 1)";
      default: return std::to_string(1 + random_.below(20));
    }
  }

  std::string boolExpr(int depth) {
    const int r = random_.below(100);
    if (r < 35) return "random_float() < " + number(std::round(random_.uniform() * 100) / 100);
    if (r < 60) return floatExpr(depth + 1) + (chance(50) ? " < " : " > ") + floatExpr(depth + 1);
    if (r < 75) return intExpr(depth + 1) + (chance(50) ? " < " : " >= ") + intExpr(depth + 1);
    if (r < 90) return std::string(chance(50) ? "not " : "") + "selected(" + customer() + ")";
    if (depth < 1) return "(" + boolExpr(depth + 1) + (chance(50) ? " and " : " or ") + boolExpr(depth + 1) + ")";
    return "count() < omega";
  }

  solver::Random& random_;
  const std::vector<ScopedVar>& scope_;
};

// Snippets are parsed inside a throwaway program so that they become trees.
std::optional<dsl::Program> parseText(const std::string& text) {
  dsl::Diagnostics ignored;
  return dsl::parse(dsl::SourceFile("<snippet>", text), ignored);
}

ExprPtr parseExpr(const std::string& text) {
  auto program = parseText("ruin snippet() {\nlet value = " + text + "\n}\n");
  if (!program || program->body.empty() || !program->body[0]->value) return nullptr;
  return std::move(program->body[0]->value);
}

dsl::Block parseStatements(const std::string& text) {
  auto program = parseText("ruin snippet() {\n" + text + "\n}\n");
  if (!program) return {};
  return std::move(program->body);
}

// `pattern` parsed, with its variable `hole_` replaced by a copy of `filling`.
ExprPtr withHole(const std::string& pattern, const Expr& filling) {
  ExprPtr e = parseExpr(pattern);
  std::function<void(ExprPtr&)> fill = [&](ExprPtr& node) {
    if (node->kind == Expr::Kind::Variable && node->name == "hole_")
      node = dsl::cloneExpr(filling);
    else
      for (auto& a : node->args) fill(a);
  };
  if (e) fill(e);
  return e;
}

// The start of a heuristic that grows its selection from a random seed, the
// members kept in an array, for at most `roundsPerCustomer` x omega rounds.
std::string growthStart(int roundsPerCustomer) {
  return "    let target = min(omega, num_customers())\n"
         "    let members = array(0)\n"
         "    let seed = random_customer()\n"
         "    select(seed)\n"
         "    members[0] = int(seed)\n"
         "    let m = 1\n"
         "    let rounds = 0\n"
         "    while count() < target and rounds < " +
         std::to_string(roundsPerCustomer) +
         " * target + 20 {\n"
         "        rounds += 1\n";
}

// O1: a program of one of several forms, its scores sampled afresh.
std::string newForm(solver::Random& random, int version) {
  std::vector<ScopedVar> scope{
      {"omega", Type::Int, false}, {"c", Type::Customer, false}, {"centre", Type::Customer, false}};
  ExprSampler s(random, scope);
  std::ostringstream out;
  const char* fill = "    while count() < target {\n        select(random_customer())\n    }\n";
  switch (random.below(version >= 2 ? 11 : 6)) {
    case 0:  // rank the centre's neighbourhood by a score
      out << "ruin ranked_neighbourhood(jitter: float = " << s.positive() << ") {\n"
          << "    let target = min(omega, num_customers())\n"
          << "    let centre = random_customer()\n"
          << "    select(centre)\n"
          << "    for c in neighbours(centre) {\n"
          << "        offer(c, -(" << s.score("c", "centre") << ") + jitter * random_float())\n"
          << "    }\n"
          << "    select_best(target - count())\n"
          << fill << "}\n";
      break;
    case 1:  // several centres, each taking a short run of its neighbours
      out << "ruin multi_centre(run: int = " << 2 + random.below(10) << ") {\n"
          << "    let target = min(omega, num_customers())\n"
          << "    while count() < target {\n"
          << "        let centre = random_customer()\n"
          << "        let taken = 0\n"
          << "        for c in neighbours(centre) {\n"
          << "            if count() >= target or taken >= run {\n"
          << "                break\n"
          << "            }\n"
          << "            if " << s.score("c", "centre") << " < " << s.score("centre", "c") << " + " << s.positive()
          << " {\n"
          << "                if select(c) {\n"
          << "                    taken += 1\n"
          << "                }\n"
          << "            }\n"
          << "        }\n"
          << "        select(centre)\n"
          << "    }\n"
          << "}\n";
      break;
    case 2:  // strings along the routes nearest a centre, chosen by a score
      out << "ruin scored_strings(length: int = " << 2 + random.below(8) << ") {\n"
          << "    let target = min(omega, num_customers())\n"
          << "    let centre = random_customer()\n"
          << "    while count() < target {\n"
          << "        for c in neighbours(centre) {\n"
          << "            if not selected(c) {\n"
          << "                offer(c, -(" << s.score("c", "centre") << "))\n"
          << "            }\n"
          << "        }\n"
          << "        let node = customer(max(1, select_best(1)))\n"
          << "        let start = centre\n"
          << "        for c in neighbours(centre) {\n"
          << "            if selected(c) {\n"
          << "                start = c\n"
          << "            }\n"
          << "        }\n"
          << "        let taken = 0\n"
          << "        let walk = start\n"
          << "        while taken < length and count() < target {\n"
          << "            walk = next(walk)\n"
          << "            if is_depot(walk) {\n"
          << "                break\n"
          << "            }\n"
          << "            select(walk)\n"
          << "            taken += 1\n"
          << "        }\n"
          << "        if node == start {\n"
          << "            centre = random_customer()\n"
          << "        } else {\n"
          << "            centre = node\n"
          << "        }\n"
          << "        if taken == 0 {\n"
          << "            select(random_customer())\n"
          << "        }\n"
          << "    }\n"
          << "}\n";
      break;
    case 3:  // a growing ring around a centre, members filtered by a score
      out << "ruin filtered_ring(step: float = " << s.positive() << ", threshold: float = " << s.weight() << ") {\n"
          << "    let target = min(omega, num_customers())\n"
          << "    let centre = random_customer()\n"
          << "    let radius = 0.0\n"
          << "    let rounds = 0\n"
          << "    while count() < target and rounds < 50 {\n"
          << "        radius += step * (1.0 + float(rounds))\n"
          << "        rounds += 1\n"
          << "        for c in neighbours(centre) {\n"
          << "            if count() < target and dist(centre, c) <= radius {\n"
          << "                if " << s.score("c", "centre") << " > threshold or random_float() < 0.5 {\n"
          << "                    select(c)\n"
          << "                }\n"
          << "            }\n"
          << "        }\n"
          << "    }\n"
          << fill << "}\n";
      break;
    case 4:  // strings cut from the routes nearest a centre, one per route (as SISR)
      out << "ruin route_strings(max_length: float = " << number(std::round((3.0 + random.uniform() * 12.0) * 10) / 10)
          << ", skip: float = " << number(std::round(random.uniform() * 40) / 100) << ") {\n"
          << "    let target = min(omega, num_customers())\n"
          << "    let centre = random_customer()\n"
          << "    let cut = array(false)\n"
          << "    for c in neighbours(centre) {\n"
          << "        if count() >= target {\n"
          << "            break\n"
          << "        }\n"
          << "        let r = route_of(c)\n"
          << "        if selected(c) or cut[int(r)] or random_float() < skip {\n"
          << "            continue\n"
          << "        }\n"
          << "        if " << (random.below(2) == 0 ? std::string("true") : s.of(Type::Bool)) << " {\n"
          << "            cut[int(r)] = true\n"
          << "            let length = random_int(1, max(1, min(route_size(r), int(max_length))))\n"
          << "            let node = c\n"
          << "            let back = random_int(0, length - 1)\n"
          << "            while back > 0 and not is_depot(prev(node)) {\n"
          << "                node = prev(node)\n"
          << "                back -= 1\n"
          << "            }\n"
          << "            let taken = 0\n"
          << "            while taken < length and count() < target and not is_depot(node) {\n"
          << "                select(node)\n"
          << "                taken += 1\n"
          << "                node = next(node)\n"
          << "            }\n"
          << "        }\n"
          << "    }\n"
          << fill << "}\n";
      break;
    // Cases 6-10: the building blocks of the LLM's answers in the live run (docs/RESULTS.md).
    case 6:  // Shaw relatedness: grow from a seed, each time the customer most related to a removed one
      out << "ruin shaw_growth(w_dist: float = " << s.positive() << ", w_demand: float = " << s.positive()
          << ", w_route: float = " << s.positive() << ", noise: float = " << s.positive() << ") {\n"
          << growthStart(4) << "        let r = customer(members[random_int(0, m - 1)])\n"
          << "        let best = depot()\n"
          << "        let best_score = 0.0\n"
          << "        for c in neighbours(r) {\n"
          << "            if not selected(c) {\n"
          << "                let related = w_dist * dist(r, c) / (1.0 + dist(r, depot())) + w_demand * abs(demand(c) "
             "- "
             "demand(r)) / capacity()\n"
          << "                if int(route_of(c)) == int(route_of(r)) {\n"
          << "                    related += w_route\n"
          << "                }\n"
          << "                related += " << s.weight() << " * (" << s.score("c", "r")
          << ") + noise * random_float()\n"
          << "                if is_depot(best) or related < best_score {\n"
          << "                    best = c\n"
          << "                    best_score = related\n"
          << "                }\n"
          << "            }\n"
          << "        }\n"
          << "        if not is_depot(best) {\n"
          << "            select(best)\n"
          << "            members[m] = int(best)\n"
          << "            m += 1\n"
          << "        }\n"
          << "    }\n"
          << fill << "}\n";
      break;
    case 7:  // route removal: a whole route near a centre, chosen by a score, then its neighbours on other routes
      out << "ruin route_removal(load_weight: float = " << s.positive() << ") {\n"
          << "    let target = min(omega, num_customers())\n"
          << "    let centre = random_customer()\n"
          << "    let chosen = route_of(centre)\n"
          << "    let best_score = 0.0\n"
          << "    let first_seen = true\n"
          << "    for c in neighbours(centre) {\n"
          << "        let score = load_weight * route_load(route_of(c)) / capacity() + " << s.weight() << " * ("
          << s.score("c", "centre") << ")\n"
          << "        if first_seen or score < best_score {\n"
          << "            chosen = route_of(c)\n"
          << "            best_score = score\n"
          << "            first_seen = false\n"
          << "        }\n"
          << "    }\n"
          << "    for c in route_customers(chosen) {\n"
          << "        if count() < target {\n"
          << "            select(c)\n"
          << "        }\n"
          << "    }\n"
          << "    for c in neighbours(centre) {\n"
          << "        if count() < target and int(route_of(c)) != int(chosen) {\n"
          << "            select(c)\n"
          << "        }\n"
          << "    }\n"
          << fill << "}\n";
      break;
    case 8:  // worst-cost removal, randomised as in Ropke and Pisinger, drawn towards a centre
      out << "ruin worst_removal(power: float = " << number(std::round((1.0 + random.uniform() * 8.0) * 10) / 10)
          << ", reach: float = " << s.positive() << ") {\n"
          << "    let target = min(omega, num_customers())\n"
          << "    let centre = random_customer()\n"
          << "    for c in customers() {\n"
          << "        let detour = dist(prev(c), c) + dist(c, next(c)) - dist(prev(c), next(c))\n"
          << "        offer(c, detour * pow(random_float(), power) - dist(c, centre) / (reach * (1.0 + dist(centre, "
             "depot()))) + "
          << s.weight() << " * (" << s.score("c", "centre") << "))\n"
          << "    }\n"
          << "    select_best(target)\n"
          << fill << "}\n";
      break;
    case 9:  // cluster growth: a frontier grown along routes or to the nearest customer of a removed one
      out << "ruin cluster_growth(p_route: float = " << number(std::round(random.uniform() * 100) / 100) << ") {\n"
          << growthStart(6) << "        let a = customer(members[random_int(0, m - 1)])\n"
          << "        let cand = depot()\n"
          << "        if random_float() < p_route {\n"
          << "            if not is_depot(next(a)) and not selected(next(a)) {\n"
          << "                cand = next(a)\n"
          << "            } else if not is_depot(prev(a)) and not selected(prev(a)) {\n"
          << "                cand = prev(a)\n"
          << "            }\n"
          << "        }\n"
          << "        if is_depot(cand) {\n"
          << "            let best_score = 0.0\n"
          << "            for c in neighbours(a) {\n"
          << "                if not selected(c) {\n"
          << "                    let score = dist(a, c) + " << s.weight() << " * (" << s.score("c", "seed") << ")\n"
          << "                    if is_depot(cand) or score < best_score {\n"
          << "                        cand = c\n"
          << "                        best_score = score\n"
          << "                    }\n"
          << "                }\n"
          << "            }\n"
          << "        }\n"
          << "        if not is_depot(cand) {\n"
          << "            if select(cand) {\n"
          << "                members[m] = int(cand)\n"
          << "                m += 1\n"
          << "            }\n"
          << "        }\n"
          << "    }\n"
          << fill << "}\n";
      break;
    case 10:  // multi-centre disks: a few centres, each near the last, each taking a disk of its neighbours
      out << "ruin multi_disks(centres: int = " << 2 + random.below(4) << ", spread: int = " << 1 + random.below(8)
          << ") {\n"
          << "    let target = min(omega, num_customers())\n"
          << "    let k = max(1, min(centres, target))\n"
          << "    let share = max(1, target / k)\n"
          << "    let centre = random_customer()\n"
          << "    let made = 0\n"
          << "    while count() < target and made < 4 * k + 4 {\n"
          << "        made += 1\n"
          << "        for c in neighbours(centre) {\n"
          << "            if not selected(c) {\n"
          << "                offer(c, -(dist(c, centre) + " << s.weight() << " * (" << s.score("c", "centre")
          << ")))\n"
          << "            }\n"
          << "        }\n"
          << "        select(centre)\n"
          << "        select_best(min(share - 1, target - count()))\n"
          << "        centre = neighbour(centre, random_int(0, min(num_neighbours() - 1, spread * share)))\n"
          << "    }\n"
          << fill << "}\n";
      break;
    default:  // a global ranking of all customers by a score, drawn near a centre
      out << "ruin global_ranking(reach: float = " << s.positive() << ") {\n"
          << "    let target = min(omega, num_customers())\n"
          << "    let centre = random_customer()\n"
          << "    for c in customers() {\n"
          << "        offer(c, -(" << s.score("c", "centre") << ") - dist(c, centre) / (reach * avg_route_size()))\n"
          << "    }\n"
          << "    select_best(target)\n"
          << fill << "}\n";
      break;
  }
  return out.str();
}

// O4: every numeric literal and parameter default moved with some probability.
std::string resampleConstants(const dsl::Program& parent, solver::Random& random) {
  dsl::Program p = dsl::cloneProgram(parent);
  TreeSites sites = collectSites(p);
  std::vector<Expr*> literals;
  for (auto& site : sites.exprs) {
    Expr& e = **site.slot;
    if (e.kind == Expr::Kind::IntLiteral || e.kind == Expr::Kind::FloatLiteral) literals.push_back(&e);
  }
  const int knobs = static_cast<int>(literals.size() + p.params.size());
  if (knobs == 0) {
    // Nothing to re-set: make a number of the heuristic a knob, scaled by a sampled factor.
    std::vector<ExprSite*> numbers;
    for (auto& site : sites.exprs)
      if (site.type == Type::Int || site.type == Type::Float) numbers.push_back(&site);
    if (numbers.empty()) return {};
    ExprSite& site = *numbers[random.below(static_cast<int>(numbers.size()))];
    const std::string factor = number(std::round(std::exp(random.uniform() * 1.4 - 0.7) * 100) / 100);
    ExprPtr e =
        withHole(site.type == Type::Int ? "int(float(hole_) * " + factor + ")" : "hole_ * " + factor, **site.slot);
    if (!e) return {};
    *site.slot = std::move(e);
    return dsl::format(p);
  }
  const double rate = std::min(1.0, 2.0 / knobs);
  auto moveFloat = [&](double v) {
    const double gaussian =
        std::sqrt(-2.0 * std::log(1.0 - random.uniform())) * std::cos(6.283185307179586 * random.uniform());
    if (v == 0.0) return std::round(gaussian * 100) / 100;
    const double moved = std::round(v * std::exp(0.5 * gaussian) * 1000) / 1000;
    return std::isfinite(moved) ? moved : v;  // a float literal is finite
  };
  // A quarter of the magnitude up or down, saturating at the ends of the int range.
  auto moveInt = [&](std::int64_t v) -> std::int64_t {
    constexpr std::int64_t lowest = std::numeric_limits<std::int64_t>::min();
    constexpr std::int64_t highest = std::numeric_limits<std::int64_t>::max();
    const std::uint64_t magnitude = v < 0 ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
    const auto step = std::max<std::int64_t>(1, static_cast<std::int64_t>(magnitude / 4));
    const std::int64_t moved =
        random.below(2) == 0 ? (v < lowest + step ? lowest : v - step) : (v > highest - step ? highest : v + step);
    return (v > 0 && moved <= 0) ? 1 : moved;
  };
  bool changed = false;
  for (Expr* e : literals) {
    if (random.uniform() >= rate) continue;
    changed = true;
    if (e->kind == Expr::Kind::IntLiteral)
      e->intValue = moveInt(e->intValue);
    else
      e->floatValue = moveFloat(e->floatValue);
  }
  for (auto& param : p.params) {
    if (random.uniform() >= rate && changed) continue;
    changed = true;
    param.defaultValue = param.type == Type::Int ? dsl::ParamValue::ofInt(moveInt(param.defaultValue.asInt()))
                                                 : dsl::ParamValue::ofFloat(moveFloat(param.defaultValue.asFloat()));
  }
  if (!changed && !literals.empty()) {
    Expr* e = literals[random.below(static_cast<int>(literals.size()))];
    if (e->kind == Expr::Kind::IntLiteral)
      e->intValue = moveInt(e->intValue);
    else
      e->floatValue = moveFloat(e->floatValue);
  }
  return dsl::format(p);
}

TokenKind flipped(TokenKind op, solver::Random& random) {
  static const TokenKind comparisons[] = {TokenKind::Less, TokenKind::LessEqual, TokenKind::Greater,
                                          TokenKind::GreaterEqual};
  switch (op) {
    case TokenKind::Less:
    case TokenKind::LessEqual:
    case TokenKind::Greater:
    case TokenKind::GreaterEqual: return comparisons[random.below(4)];
    case TokenKind::Plus: return TokenKind::Minus;
    case TokenKind::Minus: return TokenKind::Plus;
    case TokenKind::Star: return TokenKind::Slash;
    case TokenKind::Slash: return TokenKind::Star;
    default: return op;
  }
}

// O3: one structural edit of one parent.
std::string mutateStructure(const dsl::Program& parent, solver::Random& random, std::string& what) {
  dsl::Program p = dsl::cloneProgram(parent);
  TreeSites sites = collectSites(p);
  std::vector<ExprSite*> editable;
  for (auto& site : sites.exprs)
    if (site.type == Type::Float || site.type == Type::Int || site.type == Type::Bool) editable.push_back(&site);
  const int kind = random.below(6);
  if (kind <= 1 && !editable.empty()) {  // re-sample an expression, or jitter a number
    ExprSite& site = *editable[random.below(static_cast<int>(editable.size()))];
    ExprSampler s(random, site.scope);
    ExprPtr e;
    if (kind == 1 && site.type == Type::Float) {
      const std::string factor = s.positive();
      e = withHole("hole_ * (1.0 + " + factor + " * (random_float() - 0.5))", **site.slot);
      what = "put a random jitter of width " + factor + " on a number";
    } else {
      const std::string replacement = s.of(site.type);
      e = parseExpr(replacement);
      what = "re-sampled an expression as `" + replacement + "`";
    }
    if (!e) return {};
    *site.slot = std::move(e);
  } else if (kind == 2 && !editable.empty()) {  // change an operator
    std::vector<ExprSite*> binaries;
    for (ExprSite* site : editable)
      if ((*site->slot)->kind == Expr::Kind::Binary) binaries.push_back(site);
    if (binaries.empty()) return {};
    Expr& e = **binaries[random.below(static_cast<int>(binaries.size()))]->slot;
    e.op = flipped(e.op, random);
    what = "changed an operator";
  } else if (kind == 3) {  // insert a guard into a loop body
    std::vector<BlockSite*> loops;
    for (auto& b : sites.blocks)
      if (b.inLoop) loops.push_back(&b);
    if (loops.empty()) return {};
    BlockSite& site = *loops[random.below(static_cast<int>(loops.size()))];
    ExprSampler s(random, site.scope);
    const std::string condition = s.of(Type::Bool);
    const char* exit = random.below(3) == 0 ? "break" : "continue";
    const std::string guard = "if " + condition + " {\n" + exit + "\n}";
    dsl::Block inserted = parseStatements(guard);
    if (inserted.empty()) return {};
    const int at = random.below(static_cast<int>(site.block->size()) + 1);
    site.block->insert(site.block->begin() + at, std::move(inserted.front()));
    what = "inserted `if " + condition + " { " + exit + " }` into a loop";
  } else if (kind == 4) {  // drop a statement
    std::vector<std::pair<dsl::Block*, int>> droppable;
    // In a helper with a result, a return or an `if` (that may hold the
    // returns of every path) stays, so that the helper still returns.
    for (auto& b : sites.blocks)
      for (int i = 0; i < static_cast<int>(b.block->size()); ++i) {
        const Stmt::Kind k = (*b.block)[i]->kind;
        const bool mayEndAPath =
            b.helper && b.helper->result != Type::Void && (k == Stmt::Kind::Return || k == Stmt::Kind::If);
        if (k != Stmt::Kind::Let && !mayEndAPath) droppable.push_back({b.block, i});
      }
    if (droppable.empty()) return {};
    auto [block, index] = droppable[random.below(static_cast<int>(droppable.size()))];
    block->erase(block->begin() + index);
    what = "dropped a statement";
  } else {  // re-source a loop over a customer's neighbours or route
    std::vector<Stmt*> loops;
    std::function<void(dsl::Block&)> find = [&](dsl::Block& b) {
      for (auto& s : b) {
        if (s->kind == Stmt::Kind::For &&
            (s->loopSource == dsl::LoopSource::Neighbours || s->loopSource == dsl::LoopSource::RouteCustomers))
          loops.push_back(s.get());
        find(s->body);
        find(s->elseBody);
      }
    };
    find(p.body);
    if (loops.empty()) return {};
    Stmt& loop = *loops[random.below(static_cast<int>(loops.size()))];
    const bool walkRoute = loop.loopFunction == "neighbours";
    ExprPtr arg = withHole(walkRoute ? "route_of(hole_)" : "first(hole_)", *loop.loopArgs[0]);
    if (!arg) return {};
    loop.loopFunction = walkRoute ? "route_customers" : "neighbours";
    loop.loopArgs[0] = std::move(arg);
    what =
        walkRoute ? "made a neighbour loop walk the route instead" : "made a route loop walk a neighbour list instead";
  }
  return dsl::format(p);
}

void freeVariables(const Expr& e, std::set<std::string>& out) {
  if (e.kind == Expr::Kind::Variable) out.insert(e.name);
  for (const auto& a : e.args) freeVariables(*a, out);
}

bool callsHelper(const Expr& e) {
  if (e.kind == Expr::Kind::HelperCall) return true;
  return std::any_of(e.args.begin(), e.args.end(), [](const ExprPtr& a) { return callsHelper(*a); });
}

// O2: a sub-expression of the second parent grafted into the first where its
// type matches and its variables are in scope (the second's parameters are
// carried over when it needs them, except into a helper, which cannot see
// them); a sub-expression that calls a helper stays where its helper is.
std::string crossover(const dsl::Program& first, const dsl::Program& second, solver::Random& random,
                      std::string& what) {
  dsl::Program a = dsl::cloneProgram(first);
  dsl::Program b = dsl::cloneProgram(second);
  TreeSites sa = collectSites(a);
  TreeSites sb = collectSites(b);
  if (sa.exprs.empty() || sb.exprs.empty()) return {};
  for (int attempt = 0; attempt < 40; ++attempt) {
    ExprSite& donor = sb.exprs[random.below(static_cast<int>(sb.exprs.size()))];
    if ((*donor.slot)->height < 2 && random.below(4) != 0) continue;  // prefer non-trivial grafts
    ExprSite& host = sa.exprs[random.below(static_cast<int>(sa.exprs.size()))];
    if (host.type != donor.type) continue;
    // The first parent's helpers are not the second's.
    if (callsHelper(**donor.slot)) continue;
    std::set<std::string> names;
    freeVariables(**donor.slot, names);
    std::vector<const dsl::Param*> carried;
    bool fits = true;
    for (const auto& name : names) {
      bool inScope = false;
      for (const auto& v : host.scope) {
        if (v.name != name) continue;
        const auto it =
            std::find_if(donor.scope.begin(), donor.scope.end(), [&](const ScopedVar& d) { return d.name == name; });
        inScope = it != donor.scope.end() && it->type == v.type;
      }
      if (!inScope) {
        const auto param =
            std::find_if(b.params.begin(), b.params.end(), [&](const dsl::Param& q) { return q.name == name; });
        const bool clash =
            std::any_of(host.scope.begin(), host.scope.end(), [&](const ScopedVar& v) { return v.name == name; });
        // A helper does not see the heuristic's parameters: none can be carried into one.
        if (param == b.params.end() || clash || host.helper)
          fits = false;
        else
          carried.push_back(&*param);
      }
    }
    if (!fits) continue;
    for (const dsl::Param* q : carried) a.params.push_back(*q);
    *host.slot = dsl::cloneExpr(**donor.slot);
    what = "grafted an expression of the second parent into the first";
    return dsl::format(a);
  }
  return {};
}

}  // namespace

GeneratedCandidate OfflineGenerator::generate(const GenerationRequest& request) {
  solver::Random random(request.seed);
  GeneratedCandidate result;
  std::set<std::string> parentTexts;
  for (const auto& p : request.parents) parentTexts.insert(p.program->canonical);
  for (int attempt = 0; attempt < maxAttempts_; ++attempt) {
    std::string text;
    std::string what;
    const auto& parents = request.parents;
    switch (request.op) {
      case Operator::O1:
        text = newForm(random, version_);
        what = "a new form";
        break;
      case Operator::O2:
        if (parents.size() >= 2) {
          const int i = random.below(static_cast<int>(parents.size()));
          int j = random.below(static_cast<int>(parents.size()) - 1);
          if (j >= i) ++j;
          text = crossover(parents[i].program->program, parents[j].program->program, random, what);
          what += " (#" + std::to_string(parents[i].id) + " <- #" + std::to_string(parents[j].id) + ")";
        }
        break;
      case Operator::O3:
        if (!parents.empty()) text = mutateStructure(parents[0].program->program, random, what);
        break;
      case Operator::O4:
        if (!parents.empty()) text = resampleConstants(parents[0].program->program, random);
        what = "re-sampled constants and parameter defaults";
        break;
    }
    if (text.empty()) continue;
    ++result.attempts;
    dsl::Diagnostics diagnostics;
    const dsl::SourceFile file("offline.rh", text);
    auto checked = dsl::compileFrontEnd(file, diagnostics);
    if (!checked) {
      result.diagnostics = dsl::renderText(file, diagnostics);
      continue;
    }
    if (parentTexts.count(checked->canonical)) continue;  // the edit changed nothing
    result.source = checked->canonical;
    result.description = std::string(operatorName(request.op)) + ": " + what;
    result.diagnostics.clear();
    return result;
  }
  if (result.diagnostics.empty())
    result.diagnostics = "no new program in " + std::to_string(maxAttempts_) +
                         " attempts (every edit was impossible or changed nothing)";
  return result;
}

}  // namespace ails::evolve

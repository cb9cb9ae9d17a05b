#include "solver/AilsRules.h"

#include "solver/InputError.h"

namespace ails::solver {
namespace {

// A rule stored as an enum field of AilsParams, its values in the enum's order.
template <typename Enum>
RuleDescription enumRule(std::string name, std::vector<std::string> values, std::string meaning,
                         Enum AilsParams::*field) {
  return {std::move(name), std::move(values), std::move(meaning),
          [field](const AilsParams& p) { return static_cast<int>(p.*field); },
          [field](AilsParams& p, int value) { p.*field = static_cast<Enum>(value); }};
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const auto& w : words) text += (text.empty() ? "" : ", ") + w;
  return text;
}

}  // namespace

const std::vector<RuleDescription>& ruleDescriptions() {
  static const std::vector<RuleDescription> all = {
      enumRule("ls-scope", {"nodes", "routes"},
               "where the local search starts after a ruin: only the customers whose neighbours changed (nodes, "
               "as AILS-II), or every customer of a changed route and whoever has one among its varphi nearest "
               "(routes)",
               &AilsParams::searchScope),
      enumRule("schedule-clock", {"run", "first-iteration"},
               "where the clock of the d_r and eta schedules starts under a time limit: with the run, or at the "
               "first iteration (as AILS-II)",
               &AilsParams::scheduleClock),
      enumRule("move-choice", {"first", "best-per-node"},
               "which improving move of a customer the local search applies: the first found, or the best over "
               "its neighbours (AILS-II applies the best per pair of routes)",
               &AilsParams::moveChoice),
      enumRule("repair", {"ails2", "descent"},
               "how a solution left over capacity by recreate is repaired: first by AILS-II's feasibility phase, "
               "the move with the least distance per unit of excess removed over all moves between an overloaded "
               "route and one with room (ails2), or inside the local search's descent on distance + weight x "
               "excess (descent)",
               &AilsParams::repair),
      enumRule("repair-weight", {"graded", "lexicographic", "adaptive"},
               "the weight of capacity excess when the local search starts over capacity: moderate and grown "
               "while excess remains (graded), above any distance at once (lexicographic), or graded from a start "
               "adapted every 100 repairs towards 15-25 % feasible first descents (adaptive, HGS-CVRP)",
               &AilsParams::repairWeight),
      enumRule("swap-star", {"nodes", "seeds", "exact-short", "granular", "off"},
               "SWAP* between two routes: the pairs of a customer changed since the last SWAP* phase and one of "
               "its nearest (AILS-II), or all pairs where two routes have fewer; only the former (seeds); every "
               "pair, exact on short routes and granular on long ones; every neighbour pair, granular everywhere; or "
               "not at all",
               &AilsParams::swapStar),
      enumRule("recreate", {"ails2", "sisr"},
               "how ruined customers go back: AILS-II's random order and distance or cost insertion, or SISR's "
               "orders (random, demand, far, close), blinks and preference for a position with room",
               &AilsParams::recreate),
      enumRule("or-opt", {"off", "on"},
               "whether the local search also moves strings of two and three consecutive customers, in order or "
               "reversed, into the same or another route",
               &AilsParams::orOpt),
      enumRule("depot-moves", {"off", "on"},
               "whether a customer with the depot among its nearest (as AILS-II's lists hold it) also tries "
               "relocation and 2-opt* to the start of every route in the local search",
               &AilsParams::depotMoves),
      enumRule("construction", {"room", "ails2"},
               "how the first solution is built after the minimum number of routes is seeded: each customer at "
               "its cheapest position on a route with room, nearest routed neighbours first (room), or at its "
               "cheapest position on any route, capacity ignored, then repaired by the local search (ails2)",
               &AilsParams::construction),
      enumRule("intra-route", {"pooled", "after-inter"},
               "where the moves inside a route are tried: in the node passes with the others (pooled), or also "
               "in a best-improvement descent within both routes after each move between them (after-inter, "
               "AILS-II's IntraLocalSearch)",
               &AilsParams::intraRoute),
  };
  return all;
}

void setRule(AilsParams& params, const std::string& assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos) throw InputError("--rule " + assignment + ": expected NAME=VALUE");
  const std::string name = assignment.substr(0, equals), value = assignment.substr(equals + 1);
  std::vector<std::string> names;
  for (const RuleDescription& rule : ruleDescriptions()) {
    names.push_back(rule.name);
    if (rule.name != name) continue;
    for (std::size_t i = 0; i < rule.values.size(); ++i)
      if (rule.values[i] == value) return rule.set(params, static_cast<int>(i));
    throw InputError("--rule " + assignment + ": unknown value for " + name + " (choices: " + joined(rule.values) +
                     ")");
  }
  throw InputError("--rule " + assignment + ": unknown rule " + name + " (rules: " + joined(names) + ")");
}

std::vector<std::string> ruleSettings(const AilsParams& params) {
  std::vector<std::string> settings;
  for (const RuleDescription& rule : ruleDescriptions())
    settings.push_back(rule.name + "=" + rule.values[rule.get(params)]);
  return settings;
}

}  // namespace ails::solver

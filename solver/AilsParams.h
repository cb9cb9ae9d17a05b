#pragma once
// AILS-II's parameters with the paper's defaults, and the rules where this
// solver can work either as AILS-II does or in its own way (each measured in
// docs/AILS-II-DIFFERENCES.md; set by name with `--rule`, solver/AilsRules.h).

namespace ails::solver {

// Which customers a local search starts from after ruin and recreate.
enum class SearchScope {
  ChangedNodes,   // only customers whose neighbours changed (AILS-II's flags, FILO's selective caching)
  ChangedRoutes,  // every customer of a changed route and whoever has one among its varphi nearest
};

// Which of a customer's improving moves the local search applies.
enum class MoveChoice {
  First,        // the first found, neighbours nearest first
  BestPerNode,  // the best over all its neighbours, repeated until none improves
};

// The weight of the capacity excess when a local search starts over capacity
// under RepairRule::Descent (and for what the feasibility phase leaves).
enum class RepairWeight {
  Graded,         // HGS-CVRP's moderate penalty, grown a hundredfold while excess remains
  Lexicographic,  // excess first, at any distance (AILS-II's feasibility phase reduces it first)
  Adaptive,       // graded, from a start that adapts to the share of feasible first descents (HGS-CVRP)
};

// How a solution that recreate left over capacity is made feasible.
enum class RepairRule {
  Ails2Phase,  // AILS-II's feasibility phase first (solver/search/FeasibilityPhase.h)
  Descent,     // inside the local search's descent, on distance + weight x excess (RepairWeight)
};

// Which pairs SWAP* tries, and where it is exact (every customer, every
// position) or granular (neighbour pairs, positions next to neighbours).
enum class SwapStarRule {
  Nodes,       // AILS-II's: a customer changed since the last SWAP* phase with each of its varphi nearest,
               // or ExactShort's pairs where two routes have fewer pairs than that
  Seeds,       // only a changed customer with each of its varphi nearest, however short the routes
  ExactShort,  // every pair of two routes; exact where L1 L2 <= varphi (L1 + L2), granular on longer routes
  Granular,    // every neighbour pair of two routes, granular everywhere
  Off,         // no SWAP*
};

// Whether strings of two and three customers move too (solver/search/OrOpt.h).
enum class OrOptRule { Off, On };

// Whether a customer near the depot (closer than its varphi-th neighbour, where
// AILS-II's lists hold the depot) also tries the start of every route in the
// local search (the feasibility phase always does).
enum class DepotMovesRule { Off, On };

// Whether each move between two routes in the local search (node moves and
// SWAP*) is followed by a descent inside both routes, as AILS-II's IntraLocalSearch.
enum class IntraRouteRule {
  Pooled,           // intra-route moves only in the node passes, with the others
  AfterInterRoute,  // also a best-improvement descent within both routes after each inter-route move
};

// How ruined customers go back (solver/Recreate.h).
enum class RecreateRule {
  Ails2,  // random order; nearest neighbour or cheapest of varphi, drawn per iteration; capacity ignored
  Sisr,   // SISR's orders and blinks, a position with room preferred
};

// How the first solution is built, after ceil(sum q / Q) routes seeded by random customers, the others in random order.
enum class ConstructionRule {
  Room,   // the cheapest position on a route with room, next to a routed neighbour first; else a new route
  Ails2,  // the cheapest position on any route, capacity ignored; the local search's repair makes it feasible
};

// Where the clock of the decay schedules (omega's d_r, the acceptance eta) starts under a time limit.
enum class ScheduleClock {
  RunStart,        // with the run: construction and the first local search are charged
  FirstIteration,  // at the first iteration, as AILS-II
};

struct AilsParams {
  int varphi = 40;        // granular neighbourhood: nearest customers tried by moves and insertion
  int knnSize = 100;      // length of the stored neighbour lists (concentric ruin range)
  int gamma = 30;         // iterations between omega and eta updates; window of the dynamic means
  double dMin = 15;       // final reference distance between reference and local optimum
  double dMax = 30;       // initial reference distance (also the initial omega)
  double etaMin = 0.01;   // final acceptance-threshold weight
  double etaMax = 1.0;    // initial acceptance-threshold weight
  double epsilon = 0.01;  // a new best must improve by more than this
  SearchScope searchScope = SearchScope::ChangedNodes;
  ScheduleClock scheduleClock = ScheduleClock::RunStart;
  MoveChoice moveChoice = MoveChoice::First;
  RepairRule repair = RepairRule::Ails2Phase;
  RepairWeight repairWeight = RepairWeight::Graded;
  SwapStarRule swapStar = SwapStarRule::Nodes;
  RecreateRule recreate = RecreateRule::Ails2;
  OrOptRule orOpt = OrOptRule::Off;
  DepotMovesRule depotMoves = DepotMovesRule::Off;
  ConstructionRule construction = ConstructionRule::Room;
  IntraRouteRule intraRoute = IntraRouteRule::Pooled;
};

}  // namespace ails::solver

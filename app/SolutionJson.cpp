#include "app/SolutionJson.h"

#include "app/BestKnown.h"

namespace ails::app {
namespace {

nlohmann::json orNull(std::optional<double> value) { return value ? nlohmann::json(*value) : nlohmann::json(nullptr); }

long long totalDemand(const solver::Instance& instance) {
  long long total = 0;
  for (int node = 1; node < instance.numNodes(); ++node) total += instance.demand(node);
  return total;
}

}  // namespace

nlohmann::json routesJson(const solver::Instance& instance, const solver::Solution& solution) {
  nlohmann::json routes = nlohmann::json::array();
  for (const auto& route : solution.routes) {
    if (route.empty()) continue;
    long long load = 0;
    double distance = 0;
    int previous = 0;
    for (int c : route) {
      load += instance.demand(c);
      distance += instance.dist(previous, c);
      previous = c;
    }
    distance += instance.dist(previous, 0);
    routes.push_back({{"vehicle", static_cast<int>(routes.size()) + 1},
                      {"customers", route},
                      {"load", load},
                      {"cost", distance},
                      {"distance", distance}});
  }
  return routes;
}

nlohmann::json solutionDocument(const SolveFacts& f) {
  const solver::SearchResult& r = f.result;
  nlohmann::json routes = routesJson(f.instance, r.best);
  long long load = 0, customers = 0;
  for (const auto& route : routes) load += route["load"].get<long long>(), customers += route["customers"].size();
  const double ips = r.seconds > 0 ? r.iterations / r.seconds : 0;
  nlohmann::json summary = {
      {"instance", f.instance.name()},
      {"cost", f.check.cost},
      {"distance", f.check.cost},
      {"feasible", f.check.feasible},
      {"routes", f.check.routes},
      {"customers", customers},
      {"load", load},
      {"total_demand", totalDemand(f.instance)},
      {"capacity", f.instance.capacity()},
      {"bks", orNull(f.bestKnown)},
      {"gap_percent", f.bestKnown ? orNull(gapPercent(f.check.cost, *f.bestKnown)) : orNull(std::nullopt)},
      {"seed", f.seed},
      {"iterations", r.iterations},
      {"iteration_of_best", r.iterationOfBest},
      {"iterations_per_second", ips},
      {"seconds", r.seconds},
      {"seconds_to_best", r.secondsToBest},
      {"seconds_to_first_solution", r.secondsToFirstSolution},
      {"initial_cost", r.initialCost},
  };
  nlohmann::json ruins = nlohmann::json::array();
  for (const auto& u : r.ruins)
    ruins.push_back({{"name", u.name},
                     {"uses", u.uses},
                     {"improvements", u.improvements},
                     {"final_omega", u.finalOmega},
                     {"invalid_ids", u.faults.invalidIds},
                     {"underfilled_calls", u.faults.underfilled},
                     {"faulted_calls", u.faults.faultedCalls},
                     {"last_fault", u.lastFault}});
  const auto& m = r.moves;
  nlohmann::json moves = {{"relocate", m.relocate},
                          {"swap", m.swap},
                          {"two_opt", m.twoOpt},
                          {"two_opt_star", m.twoOptStar},
                          {"swap_star", m.swapStar},
                          {"or_opt", m.orOpt},
                          {"feasibility_phase", m.feasibilityPhase}};
  return {{"schema", kSolutionSchema}, {"summary", summary}, {"routes", routes}, {"ruins", ruins}, {"moves", moves}};
}

nlohmann::json checkDocument(const CheckFacts& f) {
  return {{"schema", kCheckSchema},       {"instance", f.instance.name()},
          {"solution", f.solutionPath},   {"valid", f.check.feasible},
          {"cost", f.check.cost},         {"stated_cost", orNull(f.statedCost)},
          {"routes", f.check.routes},     {"violations", f.check.violations},
          {"ignored_keys", f.ignoredKeys}};
}

}  // namespace ails::app

#include "solver/SolutionChecker.h"

#include <cmath>
#include <sstream>

namespace ails::solver {

CheckReport checkSolution(const Instance& instance, const Solution& solution, std::optional<double> claimedCost) {
  CheckReport report;
  const int n = instance.numCustomers();
  std::vector<int> visits(n + 1, 0);
  int hidden = 0;
  auto violation = [&](const std::string& m) {
    if (report.violations.size() < 50)
      report.violations.push_back(m);
    else
      ++hidden;
  };
  for (std::size_t r = 0; r < solution.routes.size(); ++r) {
    const auto& route = solution.routes[r];
    if (route.empty()) continue;
    ++report.routes;
    long long load = 0;
    int previous = 0;
    bool valid = true;
    for (int c : route) {
      if (c < 1 || c > n) {
        violation("route " + std::to_string(r + 1) + ": customer " + std::to_string(c) + " outside 1.." +
                  std::to_string(n));
        valid = false;
        continue;
      }
      ++visits[c];
      load += instance.demand(c);
      report.cost += instance.dist(previous, c);
      previous = c;
    }
    if (valid) report.cost += instance.dist(previous, 0);
    if (load > instance.capacity())
      violation("route " + std::to_string(r + 1) + ": load " + std::to_string(load) + " over capacity " +
                std::to_string(instance.capacity()));
  }
  for (int c = 1; c <= n; ++c) {
    if (visits[c] == 0) violation("customer " + std::to_string(c) + " is not visited");
    if (visits[c] > 1)
      violation("customer " + std::to_string(c) + " is visited " + std::to_string(visits[c]) + " times");
  }
  if (claimedCost && std::fabs(*claimedCost - report.cost) > 1e-6 * std::max(1.0, std::fabs(report.cost))) {
    std::ostringstream m;
    m.precision(12);
    m << "claimed cost " << *claimedCost << " differs from the recomputed cost " << report.cost;
    report.violations.insert(report.violations.begin(), m.str());
  }
  if (hidden) report.violations.push_back("... and " + std::to_string(hidden) + " more violations");
  report.feasible = report.violations.empty();
  return report;
}

}  // namespace ails::solver

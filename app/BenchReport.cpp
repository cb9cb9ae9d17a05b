#include "app/BenchReport.h"

#include "app/BestKnown.h"
#include "app/Svg.h"
#include "solver/InputError.h"
#include "solver/SolutionIo.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace ails::app {
namespace fs = std::filesystem;

std::string benchTable(const std::vector<BenchRun>& runs, const std::string& title) {
  std::ostringstream out;
  out << "### " << title << "\n\n"
      << "| instance | n | seed | BKS | cost | gap % | time to best (s) | iterations | it/s |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
  double gapSum = 0, ttbSum = 0;
  int gapCount = 0, failures = 0;
  char line[400];
  for (const BenchRun& r : runs) {
    if (!r.feasible) {
      ++failures;
      out << "| " << r.name << " | " << r.n << " | " << r.seed << " | | FAILED: " << r.error << " | | | | |\n";
      continue;
    }
    std::string gap = "";
    if (r.bks) {
      const double g = gapPercent(r.cost, *r.bks);
      gapSum += g, ++gapCount;
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3f", g);
      gap = buf;
    }
    ttbSum += r.secondsToBest;
    std::snprintf(line, sizeof line, "| %s | %d | %u | %s | %s | %s | %.1f | %lld | %.0f |\n", r.name.c_str(), r.n,
                  r.seed, r.bks ? solver::formatCost(*r.bks).c_str() : "", solver::formatCost(r.cost).c_str(),
                  gap.c_str(), r.secondsToBest, r.iterations, r.seconds > 0 ? r.iterations / r.seconds : 0.0);
    out << line;
  }
  const int ok = static_cast<int>(runs.size()) - failures;
  std::snprintf(line, sizeof line, "| **average** | | | | | **%.3f** | %.1f | | |\n",
                gapCount ? gapSum / gapCount : 0.0, ok ? ttbSum / ok : 0.0);
  out << line << "\n" << ok << " of " << runs.size() << " runs feasible and checked";
  if (failures) out << "; " << failures << " FAILED";
  out << ".\n";
  return out.str();
}

void writeBenchCsv(const std::string& path, const std::vector<BenchRun>& runs) {
  std::ofstream csv(path);
  if (!csv) throw solver::inputErrorIn(path, "cannot open for writing");
  csv << "instance,n,seed,bks,cost,gap_percent,seconds,time_to_best,iterations,feasible\n";
  for (const BenchRun& r : runs)
    csv << r.name << ',' << r.n << ',' << r.seed << ',' << (r.bks ? solver::formatCost(*r.bks) : "") << ','
        << solver::formatCost(r.cost) << ',' << (r.bks && r.feasible ? std::to_string(gapPercent(r.cost, *r.bks)) : "")
        << ',' << r.seconds << ',' << r.secondsToBest << ',' << r.iterations << ',' << (r.feasible ? 1 : 0) << '\n';
}

// Time on a log axis, from the first solution: the first second holds most of
// the descent. The gap on a linear axis from 0: a log axis cannot show a run
// that reaches the best-known cost (gap 0), and gap points read directly.
void drawBenchCurves(const std::string& dir, const std::vector<BenchRun>& runs) {
  fs::create_directories(dir);
  std::map<std::string, std::vector<Curve>> byInstance;
  std::map<std::string, bool> hasBks;
  for (const BenchRun& r : runs) {
    Curve c{"seed " + std::to_string(r.seed), {}};
    for (const auto& t : r.trace) c.points.emplace_back(t.seconds, r.bks ? gapPercent(t.bestCost, *r.bks) : t.bestCost);
    if (!c.points.empty()) {
      if (r.seconds > c.points.back().first) c.points.emplace_back(r.seconds, c.points.back().second);
      char last[48];
      std::snprintf(last, sizeof last, r.bks ? " (final %.3f %%)" : " (final %.0f)", c.points.back().second);
      c.label += last;
    }
    byInstance[r.name].push_back(c);
    hasBks[r.name] = r.bks.has_value();
  }
  for (const auto& [name, curves] : byInstance)
    writeCurves((fs::path(dir) / (name + ".svg")).string(), curves, name + ": best solution over time",
                "seconds (log scale)", hasBks[name] ? "gap to BKS (%)" : "cost", CurveAxes{true, hasBks[name]});
}

}  // namespace ails::app

#include "app/PairedReport.h"

#include "solver/SolutionIo.h"
#include "stats/Means.h"
#include "stats/PairedComparison.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace ails::app {
namespace {

const stats::BootstrapOptions kBootstrap{10000, 0.95, 1};

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::vector<std::string> instancesInOrder(const std::vector<RunRecord>& records) {
  std::vector<std::string> out;
  for (const RunRecord& r : records)
    if (std::find(out.begin(), out.end(), r.instance) == out.end()) out.push_back(r.instance);
  return out;
}

std::vector<const RunRecord*> runsOf(const std::vector<RunRecord>& records, const std::string& arm,
                                     const std::string& instance) {
  std::vector<const RunRecord*> out;
  for (const RunRecord& r : records)
    if (r.arm == arm && r.instance == instance) out.push_back(&r);
  return out;
}

// Per instance, the mean gap of the arm's runs that gave a solution (on instances with a BKS).
std::map<std::string, double> meanGapByInstance(const std::vector<RunRecord>& records, const std::string& arm) {
  std::vector<std::string> instances;
  std::vector<double> gaps;
  for (const RunRecord& r : records)
    if (r.arm == arm && r.ok() && r.gap) instances.push_back(r.instance), gaps.push_back(*r.gap);
  std::map<std::string, double> out;
  for (const stats::GroupMean& g : stats::groupMeans(instances, gaps)) out[g.group] = g.mean;
  return out;
}

// An arm's cell on an instance: its mean gap (without a BKS, its mean cost), marked when runs failed.
std::string gapCell(const std::vector<const RunRecord*>& runs, const std::map<std::string, double>& meanGaps) {
  std::vector<double> costs;
  for (const RunRecord* r : runs)
    if (r->ok()) costs.push_back(*r->cost);
  const std::size_t bad = runs.size() - costs.size();
  if (costs.empty()) return bad ? "FAILED (" + std::to_string(bad) + ")" : "";
  const auto gap = meanGaps.find(runs.front()->instance);
  std::string cell =
      gap != meanGaps.end() ? format("%.3f", gap->second) : "cost " + solver::formatCost(stats::mean(costs));
  if (bad) cell += " (" + std::to_string(bad) + " of " + std::to_string(runs.size()) + " failed)";
  return cell;
}

// The budget column's head: its unit when every run has the same, else each cell names its own.
std::optional<BudgetUnit> commonUnit(const std::vector<RunRecord>& records) {
  for (const RunRecord& r : records)
    if (r.budgetUnit != records.front().budgetUnit) return std::nullopt;
  return records.front().budgetUnit;
}

void gapTable(std::ostringstream& out, const std::vector<RunRecord>& records, const std::vector<std::string>& arms) {
  const auto unit = commonUnit(records);
  out << "| instance | budget" << (unit ? std::string(" (") + budgetUnitName(*unit) + ")" : std::string()) << " |";
  for (const auto& arm : arms) out << ' ' << arm << " gap % |";
  out << "\n|---|---|";
  for (std::size_t i = 0; i < arms.size(); ++i) out << "---|";
  out << '\n';
  std::map<std::string, std::map<std::string, double>> meanGaps;
  for (const auto& arm : arms) meanGaps[arm] = meanGapByInstance(records, arm);
  for (const std::string& instance : instancesInOrder(records)) {
    const RunRecord* last = nullptr;
    for (const RunRecord& r : records)
      if (r.instance == instance) last = &r;
    out << "| " << instance << " | "
        << (unit ? format("%g", last->budget) : describeBudget(last->budget, last->budgetUnit)) << " |";
    for (const auto& arm : arms) out << ' ' << gapCell(runsOf(records, arm, instance), meanGaps[arm]) << " |";
    out << '\n';
  }
  // The mean over the instances, each counted once whatever its number of good runs.
  out << "| **mean** | |";
  for (const auto& arm : arms) {
    std::vector<double> means;
    for (const auto& [instance, gap] : meanGaps[arm]) means.push_back(gap);
    out << (means.empty() ? std::string(" |") : " **" + format("%.3f", stats::mean(means)) + "** |");
  }
  out << "\n\n";
}

using PairKey = std::pair<std::string, unsigned>;

std::string wilcoxonCell(const stats::WilcoxonResult& w) {
  if (w.nonZero == 0) return "1 (all ties)";
  return format("%.3g", w.pValue) + (w.exact ? " (exact)" : " (normal)");
}

std::map<PairKey, double> gapsByPair(const std::vector<RunRecord>& records, const std::string& arm) {
  std::map<PairKey, double> out;
  for (const RunRecord& r : records)
    if (r.arm == arm && r.ok() && r.gap) out[{r.instance, r.seed}] = *r.gap;
  return out;
}

void comparisonTable(std::ostringstream& out, const std::vector<RunRecord>& records,
                     const std::vector<std::string>& arms, double tieTolerance) {
  const std::string& reference = arms.front();
  out << "Each arm against **" << reference << "**, pair by pair (same instance and seed); difference = arm - "
      << reference << " in percentage points of gap, negative: the arm is better.\n\n"
      << "| arm | pairs | mean difference (pp) | 95 % CI (pp) | wins / ties / losses | Wilcoxon p |\n"
      << "|---|---|---|---|---|---|\n";
  const auto referenceGaps = gapsByPair(records, reference);
  for (std::size_t a = 1; a < arms.size(); ++a) {
    const auto armGaps = gapsByPair(records, arms[a]);
    std::set<PairKey> attempted;
    for (const RunRecord& r : records)
      if (r.arm == reference || r.arm == arms[a]) attempted.insert({r.instance, r.seed});
    std::vector<double> ref, cand;
    for (const auto& [key, gap] : referenceGaps)
      if (const auto it = armGaps.find(key); it != armGaps.end()) ref.push_back(gap), cand.push_back(it->second);
    out << "| " << arms[a] << " | " << ref.size();
    if (ref.size() != attempted.size()) out << " of " << attempted.size();
    if (ref.empty()) {
      out << " | | | | |\n";
      continue;
    }
    const stats::PairedComparison c = stats::comparePaired(ref, cand, {tieTolerance, kBootstrap});
    out << " | " << format("%+.3f", c.meanDifference) << " | [" << format("%+.3f", c.interval.low) << ", "
        << format("%+.3f", c.interval.high) << "] | " << c.wins << " / " << c.ties << " / " << c.losses << " | "
        << wilcoxonCell(c.wilcoxon) << " |\n";
  }
  out << '\n';
}

void speedTable(std::ostringstream& out, const std::vector<RunRecord>& records, const std::vector<std::string>& arms) {
  out << "| arm | runs | ok | checked | iterations/s | wall seconds per run |\n|---|---|---|---|---|---|\n";
  for (const auto& arm : arms) {
    int runs = 0, ok = 0, checked = 0;
    double iterations = 0, searchSeconds = 0, wall = 0;
    for (const RunRecord& r : records) {
      if (r.arm != arm) continue;
      ++runs, wall += r.seconds;
      if (!r.ok()) continue;
      ++ok, checked += r.checked;
      if (r.iterations && r.searchSeconds) iterations += *r.iterations, searchSeconds += *r.searchSeconds;
    }
    out << "| " << arm << " | " << runs << " | " << ok << " | " << checked << " | "
        << (searchSeconds > 0 ? format("%.0f", iterations / searchSeconds) : std::string("n/a")) << " | "
        << (runs ? format("%.2f", wall / runs) : std::string()) << " |\n";
  }
  out << '\n';
}

void footnotes(std::ostringstream& out, const std::vector<RunRecord>& records, const std::vector<std::string>& arms,
               double tieTolerance) {
  if (arms.size() > 1)
    out << "- wins / ties / losses: pairs where the arm's gap is lower than, within " << format("%g", tieTolerance)
        << " pp of, or higher than the reference's. CI: percentile bootstrap of the mean difference, "
        << kBootstrap.resamples << " resamples of the pairs (seed " << kBootstrap.seed
        << "). Wilcoxon: two-sided signed-rank test, zero differences dropped; exact up to 50 pairs without tied "
           "ranks, else the normal approximation with tie and continuity corrections.\n";
  for (const auto& arm : arms) {
    std::set<std::string> notes;
    int unchecked = 0;
    for (const RunRecord& r : records)
      if (r.arm == arm && r.ok()) {
        unchecked += !r.checked;
        if (!r.note.empty()) notes.insert(r.note);
      }
    if (unchecked) out << "- " << arm << ": " << unchecked << " solution(s) not re-checked by the checker.\n";
    for (const auto& note : notes) out << "- " << arm << ": " << note << ".\n";
  }
  for (const RunRecord& r : records)
    if (!r.ok() && std::find(arms.begin(), arms.end(), r.arm) != arms.end())
      out << "- **" << statusName(r.status) << "**: " << r.arm << " on " << r.instance << " seed " << r.seed << ": "
          << r.note << '\n';
}

}  // namespace

std::vector<std::string> armsInOrder(const std::vector<RunRecord>& records) {
  std::vector<std::string> out;
  for (const RunRecord& r : records)
    if (std::find(out.begin(), out.end(), r.arm) == out.end()) out.push_back(r.arm);
  return out;
}

std::string pairedReport(const std::vector<RunRecord>& all, const PairedReportOptions& options) {
  const std::vector<std::string> arms = options.arms.empty() ? armsInOrder(all) : options.arms;
  std::vector<RunRecord> records;
  for (const RunRecord& r : all)
    if (std::find(arms.begin(), arms.end(), r.arm) != arms.end()) records.push_back(r);
  std::ostringstream out;
  out << "### " << options.title << "\n\n";
  if (records.empty()) return out.str() + "No runs.\n";
  gapTable(out, records, arms);
  if (arms.size() > 1) comparisonTable(out, records, arms, options.tieTolerance);
  speedTable(out, records, arms);
  footnotes(out, records, arms, options.tieTolerance);
  const auto ok = std::count_if(records.begin(), records.end(), [](const RunRecord& r) { return r.ok(); });
  out << "\n" << ok << " of " << records.size() << " runs gave a solution";
  if (ok < static_cast<long>(records.size())) out << "; " << records.size() - ok << " FAILED";
  out << ".\n";
  return out.str();
}

}  // namespace ails::app

#include "app/EarlyStopReport.h"

#include "evolve/StopRuleSimulation.h"

#include <cstdio>
#include <sstream>
#include <vector>

namespace ails::app {

namespace {

std::string describeRule(const evolve::EvolveConfig& c) {
  char text[120];
  if (c.earlyStopRule == evolve::EarlyStopRule::Paper)
    std::snprintf(text, sizeof text, "paper, p = %.2f", c.earlyStopFloor);
  else
    std::snprintf(text, sizeof text, "paired-test, at least %d runs, z = %.1f", c.earlyStopMinRuns, c.earlyStopZ);
  return text;
}

std::string row(const evolve::EvolveConfig& rule, const evolve::StopRuleOutcome& o) {
  char text[240];
  std::snprintf(
      text, sizeof text, "| %s | %d of %d | %d | %s | %.0f %% |\n", describeRule(rule).c_str(), o.stopped, o.judged,
      o.falseStops,
      o.stopped > 0 ? (std::to_string(static_cast<int>(100.0 * o.falseStopRate() + 0.5)) + " %").c_str() : "-",
      100.0 * o.saving());
  return text;
}

}  // namespace

std::string earlyStopSection(const evolve::Archive& archive, bool sweep) {
  const evolve::EvolveConfig config = evolve::configFromJson(archive.config());
  std::ostringstream out;
  out << "\n## Early stopping\n\n";
  if (config.earlyStop) {
    int stopped = 0;
    for (const auto& c : archive.candidates()) stopped += c.status == evolve::CandidateStatus::EarlyStopped;
    out << "- rule: " << describeRule(config) << "; it stopped " << stopped << " candidates\n"
        << "- how many of them beat the worst member they were stopped against (false stops) is measured on a replay "
           "that evaluates them in full: `ails evolve --replay ARCHIVE --no-early-stop --archive full.sqlite`, then "
           "`ails evolve report full.sqlite`\n";
    return out.str();
  }
  std::vector<evolve::EvolveConfig> rules;
  evolve::EvolveConfig rule;  // the defaults
  rules.push_back(rule);
  rule.earlyStopRule = evolve::EarlyStopRule::Paper;
  rules.push_back(rule);
  if (sweep) {
    rule.earlyStopRule = evolve::EarlyStopRule::PairedTest;
    for (int minRuns : {2, 4, 6, 10})
      for (double z : {0.0, 0.5, 1.0, 1.5, 2.0}) {
        rule.earlyStopMinRuns = minRuns, rule.earlyStopZ = z;
        rules.push_back(rule);
      }
  }
  out << "Every candidate was evaluated in full; what a rule would have done, judged on the same runs against the "
         "same worst member (a false stop: the candidate's fitness beat that member's):\n\n"
      << "| rule | stopped | false stops | false-stop rate | runs saved |\n|---|---|---|---|---|\n";
  for (const auto& r : rules) out << row(r, evolve::simulateStopRule(archive, r));
  return out.str();
}

}  // namespace ails::app

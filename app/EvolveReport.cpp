#include "app/EvolveReport.h"

#include "evolve/EvolveConfig.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

namespace ails::app {
namespace {

std::string format(const char* pattern, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, pattern, value);
  return buf;
}

std::string percent(double part, double whole) { return whole > 0 ? format("%.0f %%", 100.0 * part / whole) : "-"; }

struct RunFigures {
  std::vector<evolve::CandidateRecord> candidates;
  std::map<long long, const evolve::CandidateRecord*> byId;
  std::map<long long, double> cpuByCandidate;
  double cpu = 0;
  long long runs = 0;
  long long promptTokens = 0, completionTokens = 0, llmCalls = 0;
};

RunFigures gather(const evolve::Archive& archive) {
  RunFigures f;
  f.candidates = archive.candidates();
  for (const auto& c : f.candidates) f.byId[c.id] = &c;
  for (const auto& e : archive.allEvaluations()) {
    f.cpu += e.result.cpuSeconds;
    f.cpuByCandidate[e.candidate] += e.result.cpuSeconds;
    ++f.runs;
  }
  for (const auto& call : archive.llmCalls()) {
    f.promptTokens += call.promptTokens;
    f.completionTokens += call.completionTokens;
    ++f.llmCalls;
  }
  return f;
}

int countStatus(const RunFigures& f, evolve::CandidateStatus status) {
  return static_cast<int>(
      std::count_if(f.candidates.begin(), f.candidates.end(), [&](const auto& c) { return c.status == status; }));
}

}  // namespace

std::string summarizeEvolution(const evolve::Archive& archive) {
  const RunFigures f = gather(archive);
  std::ostringstream out;
  const evolve::CandidateRecord* best = nullptr;
  for (const auto& c : f.candidates)
    if (c.fitness && (!best || *c.fitness < *best->fitness)) best = &c;
  out << f.candidates.size() << " candidates: " << countStatus(f, evolve::CandidateStatus::Evaluated) << " evaluated, "
      << countStatus(f, evolve::CandidateStatus::EarlyStopped) << " stopped early, "
      << countStatus(f, evolve::CandidateStatus::Duplicate) << " duplicates, "
      << countStatus(f, evolve::CandidateStatus::Faulty) << " faulty, "
      << countStatus(f, evolve::CandidateStatus::Invalid) << " invalid, "
      << countStatus(f, evolve::CandidateStatus::Rejected) << " rejected by the pre-screen, "
      << countStatus(f, evolve::CandidateStatus::Pending) + countStatus(f, evolve::CandidateStatus::Generated)
      << " not finished; " << f.runs << " solver runs, " << format("%.2f", f.cpu / 3600.0) << " CPU-hours\n";
  if (best)
    out << "best: #" << best->id << " (generation " << best->generation << ", " << best->op << ") "
        << format("%.4f", *best->fitness) << " % mean gap\n";
  out << "archive: " << archive.path() << "\n";
  return out.str();
}

std::string evolutionReport(const evolve::Archive& archive) {
  const RunFigures f = gather(archive);
  const evolve::EvolveConfig config = evolve::configFromJson(archive.config());
  std::ostringstream out;
  out << summarizeEvolution(archive) << '\n';

  out << "## Population per generation (mean gap %, lower is better)\n\n"
      << "| generation | members | best | mean | worst | new members | candidates | evaluated | CPU h |\n"
      << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (int g = 0; g <= config.generations; ++g) {
    const auto members = archive.population(g);
    if (!members) break;
    double best = std::numeric_limits<double>::infinity(), worst = -best, sum = 0;
    int fresh = 0;
    for (long long id : *members) {
      const double v = *f.byId.at(id)->fitness;
      best = std::min(best, v), worst = std::max(worst, v), sum += v;
      if (f.byId.at(id)->generation == g) ++fresh;
    }
    int made = 0, evaluated = 0;
    double cpu = 0;
    for (const auto& c : f.candidates) {
      if (c.generation != g) continue;
      ++made;
      if (c.status == evolve::CandidateStatus::Evaluated) ++evaluated;
      if (auto it = f.cpuByCandidate.find(c.id); it != f.cpuByCandidate.end()) cpu += it->second;
    }
    out << "| " << g << " | " << members->size() << " | " << format("%.4f", best) << " | "
        << format("%.4f", sum / static_cast<double>(members->size())) << " | " << format("%.4f", worst) << " | "
        << fresh << " | " << made << " | " << evaluated << " | " << format("%.2f", cpu / 3600.0) << " |\n";
  }

  // Validity: a program that checks and passes the probes. Improvement: the
  // candidate beat its best parent; entered: it joined the next population.
  out << "\n## Operators\n\n| operator | candidates | valid | duplicates | stopped early | evaluated | beat best "
         "parent | entered population |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  std::map<long long, bool> entered;
  for (int g = 0; g <= config.generations; ++g)
    if (const auto members = archive.population(g))
      for (long long id : *members) entered[id] = true;
  for (const std::string op : {"seed", "O1", "O2", "O3", "O4"}) {
    int made = 0, valid = 0, duplicates = 0, early = 0, evaluated = 0, withParents = 0, better = 0, joined = 0;
    for (const auto& c : f.candidates) {
      if (c.op != op) continue;
      ++made;
      const bool ok = c.status != evolve::CandidateStatus::Invalid && c.status != evolve::CandidateStatus::Faulty;
      valid += ok;
      duplicates += c.status == evolve::CandidateStatus::Duplicate;
      early += c.status == evolve::CandidateStatus::EarlyStopped;
      if (c.status != evolve::CandidateStatus::Evaluated) continue;
      ++evaluated;
      joined += entered.count(c.id) > 0;
      double bestParent = std::numeric_limits<double>::infinity();
      for (long long p : c.parents)
        if (auto it = f.byId.find(p); it != f.byId.end() && it->second->fitness)
          bestParent = std::min(bestParent, *it->second->fitness);
      if (c.parents.empty()) continue;
      ++withParents;
      better += *c.fitness < bestParent;
    }
    if (made == 0) continue;
    out << "| " << op << " | " << made << " | " << percent(valid, made) << " | " << duplicates << " | " << early
        << " | " << evaluated << " | " << percent(better, withParents) << " | " << percent(joined, evaluated) << " |\n";
  }

  // How often the generator's first program checks, and what the repair turns
  // (the checker's diagnostics sent back) recover.
  out << "\n## Answers per operator\n\n"
         "| operator | prompts | checked first try | checked after repair | never checked | repair turns |\n"
      << "|---|---:|---:|---:|---:|---:|\n";
  for (const std::string op : {"O1", "O2", "O3", "O4"}) {
    int prompts = 0, firstTry = 0, repaired = 0, never = 0, repairTurns = 0;
    for (const auto& c : f.candidates) {
      if (c.op != op) continue;
      ++prompts;
      repairTurns += std::max(c.attempts - 1, 0);
      if (c.status == evolve::CandidateStatus::Invalid)
        ++never;
      else if (c.attempts > 1)
        ++repaired;
      else
        ++firstTry;
    }
    if (prompts == 0) continue;
    out << "| " << op << " | " << prompts << " | " << firstTry << " (" << percent(firstTry, prompts) << ") | "
        << repaired << " | " << never << " | " << repairTurns << " |\n";
  }

  const double hours = f.cpu / 3600.0;
  const int evaluated = countStatus(f, evolve::CandidateStatus::Evaluated);
  const int early = countStatus(f, evolve::CandidateStatus::EarlyStopped);
  const int duplicates = countStatus(f, evolve::CandidateStatus::Duplicate);
  const int screenedOut =
      duplicates + countStatus(f, evolve::CandidateStatus::Faulty) + countStatus(f, evolve::CandidateStatus::Invalid);
  out << "\n## Cost\n\n"
      << "- evaluation CPU time: " << format("%.2f", hours) << " h over " << f.runs << " solver runs\n"
      << "- candidates settled per CPU-hour: "
      << (hours > 0 ? format("%.1f", (evaluated + early + screenedOut) / hours) : "-")
      << " (fully evaluated: " << (hours > 0 ? format("%.1f", evaluated / hours) : "-") << ")\n"
      << "- skipped as duplicates: " << percent(duplicates, static_cast<double>(f.candidates.size()))
      << ", stopped early: " << percent(early, static_cast<double>(f.candidates.size())) << " of "
      << f.candidates.size() << " candidates\n"
      << "- LLM: " << f.llmCalls << " calls, " << f.promptTokens << " prompt + " << f.completionTokens
      << " completion tokens\n";

  const auto votes = archive.prescreens();
  if (!votes.empty()) {
    // The truth: whether the candidate's fitness beat the population's worst when it was voted on.
    int tt = 0, tf = 0, ft = 0, ff = 0, rejected = 0;
    double savedCpu = 0;
    std::map<int, double> worstAt;
    for (int g = 0; g <= config.generations; ++g)
      if (const auto members = archive.population(g)) worstAt[g + 1] = *f.byId.at(members->back())->fitness;
    double meanCpu = 0;
    if (!f.cpuByCandidate.empty()) meanCpu = f.cpu / static_cast<double>(f.cpuByCandidate.size());
    for (const auto& v : votes) {
      const auto* c = f.byId.at(v.candidate);
      if (!v.evaluate && !v.audited) {
        ++rejected;
        savedCpu += meanCpu;
        continue;
      }
      const bool good = c->fitness && worstAt.count(c->generation) && *c->fitness < worstAt[c->generation];
      (good ? (v.evaluate ? tt : tf) : (v.evaluate ? ft : ff))++;
    }
    const int known = tt + tf + ft + ff;
    out << "\n## Pre-screen (Vote-" << config.prescreenVotes << ")\n\n"
        << "- votes: " << votes.size() << "; rejected without evaluation: " << rejected << " (about "
        << format("%.2f", savedCpu / 3600.0) << " CPU-hours saved)\n"
        << "- with a known outcome (" << known << "): TT " << tt << ", TF " << tf << ", FT " << ft << ", FF " << ff
        << " (first letter: it beat the worst member; second: the vote said evaluate)\n"
        << "- precision (beat the worst, of those voted yes): " << percent(tt, tt + ft)
        << "; correct decisions: " << percent(tt + ff, known) << "\n";
  }
  return out.str();
}

}  // namespace ails::app

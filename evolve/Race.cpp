#include "evolve/Race.h"

#include "stats/Wilcoxon.h"

#include <limits>
#include <stdexcept>

namespace ails::evolve {

Race::Race(const std::vector<long long>& contenders, const std::vector<long long>& references, double alpha,
           int firstTest)
    : alpha_(alpha), firstTest_(firstTest) {
  for (long long id : contenders) entrants_.push_back({id, false, {}, 0, 1});
  for (long long id : references) entrants_.push_back({id, true, {}, 0, 1});
}

std::vector<long long> Race::running() const {
  std::vector<long long> ids;
  for (const auto& e : entrants_)
    if (e.leftAfter == 0) ids.push_back(e.id);
  return ids;
}

double Race::meanOf(const RaceEntrant& e) const {
  double sum = 0;
  for (double g : e.gaps) sum += g;
  return e.gaps.empty() ? 0 : sum / static_cast<double>(e.gaps.size());
}

long long Race::leader() const {
  long long id = 0;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& e : entrants_)
    if (e.leftAfter == 0 && meanOf(e) < best) best = meanOf(e), id = e.id;
  return id;
}

long long Race::bestContender() const {
  long long id = 0;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& e : entrants_)
    if (!e.reference && e.leftAfter == 0 && meanOf(e) < best) best = meanOf(e), id = e.id;
  return id;
}

void Race::addBlock(const std::map<long long, double>& gaps) {
  for (auto& e : entrants_)
    if (e.leftAfter == 0) {
      const auto it = gaps.find(e.id);
      if (it == gaps.end()) throw std::invalid_argument("a running entrant has no result on the block");
      e.gaps.push_back(it->second);
    }
  ++blocks_;
  if (blocks_ < firstTest_) return;
  const long long leaderId = leader();
  const RaceEntrant* leading = nullptr;
  for (const auto& e : entrants_)
    if (e.id == leaderId) leading = &e;
  for (auto& e : entrants_) {
    if (e.leftAfter != 0 || e.id == leaderId) continue;
    std::vector<double> differences(e.gaps.size());
    for (std::size_t b = 0; b < e.gaps.size(); ++b) differences[b] = e.gaps[b] - leading->gaps[b];
    e.pAgainstLeader = stats::wilcoxonSignedRank(differences).pValue;
    if (!e.reference && e.pAgainstLeader < alpha_ && meanOf(e) > meanOf(*leading)) e.leftAfter = blocks_;
  }
}

}  // namespace ails::evolve

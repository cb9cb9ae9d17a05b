#pragma once
// Racing as F-race and irace do it (Birattari et al. 2002; Lopez-Ibanez et
// al. 2016): every entrant runs on the same blocks (a block is an instance
// and a seed), one block at a time. From `firstTest` blocks on, after each
// block, a contender whose gaps are significantly worse than the leader's on
// the same blocks (two-sided Wilcoxon signed-rank p < alpha, and a higher
// mean) leaves the race, so that the budget goes to the contenders still in
// it. References (the seed heuristics) never leave: the winner is compared
// with them on every block.

#include <map>
#include <vector>

namespace ails::evolve {

struct RaceEntrant {
  long long id = 0;
  bool reference = false;
  std::vector<double> gaps;   // one per block it ran, in block order
  int leftAfter = 0;          // blocks run when it left; 0 while it is in
  double pAgainstLeader = 1;  // at the last test
};

class Race {
 public:
  Race(const std::vector<long long>& contenders, const std::vector<long long>& references, double alpha, int firstTest);

  // The entrants still in, contenders first, each in the order given.
  std::vector<long long> running() const;
  // The gap of every running entrant on the next block; then the test.
  void addBlock(const std::map<long long, double>& gaps);
  int blocks() const { return blocks_; }
  // The running entrant (references included) with the lowest mean gap.
  long long leader() const;
  // The running contender with the lowest mean gap; 0 when none is left.
  long long bestContender() const;
  const std::vector<RaceEntrant>& entrants() const { return entrants_; }

 private:
  double meanOf(const RaceEntrant& e) const;

  std::vector<RaceEntrant> entrants_;
  double alpha_;
  int firstTest_;
  int blocks_ = 0;
};

}  // namespace ails::evolve

#pragma once
// Two samples measured on the same pairs (for a benchmark: the same instance and
// seed), compared pair by pair. Smaller values are better (costs, gaps).

#include "stats/Bootstrap.h"
#include "stats/Wilcoxon.h"

#include <cstddef>
#include <vector>

namespace ails::stats {

struct PairedOptions {
  double tieTolerance = 0;  // |candidate - reference| at or below this is a tie (and a zero for Wilcoxon)
  BootstrapOptions bootstrap;
};

struct PairedComparison {
  std::size_t pairs = 0;
  double meanDifference = 0;  // mean of candidate - reference: negative when the candidate is lower
  Interval interval;          // the bootstrap interval of meanDifference
  int wins = 0;               // pairs where the candidate is lower by more than the tolerance
  int ties = 0;
  int losses = 0;  // pairs where it is higher by more than the tolerance
  WilcoxonResult wilcoxon;
};

// reference[i] and candidate[i] belong to pair i. Throws std::invalid_argument
// when the lengths differ or there are no pairs.
PairedComparison comparePaired(const std::vector<double>& reference, const std::vector<double>& candidate,
                               const PairedOptions& options = {});

}  // namespace ails::stats

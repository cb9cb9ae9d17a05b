#include "stats/PairedComparison.h"

#include "stats/Means.h"

#include <cmath>
#include <stdexcept>

namespace ails::stats {

PairedComparison comparePaired(const std::vector<double>& reference, const std::vector<double>& candidate,
                               const PairedOptions& options) {
  if (reference.size() != candidate.size())
    throw std::invalid_argument("comparePaired: the samples must have the same length");
  if (reference.empty()) throw std::invalid_argument("comparePaired: no pairs");
  std::vector<double> differences(reference.size());
  PairedComparison c;
  c.pairs = reference.size();
  for (std::size_t i = 0; i < reference.size(); ++i) {
    const double d = differences[i] = candidate[i] - reference[i];
    if (std::abs(d) <= options.tieTolerance)
      ++c.ties;
    else
      ++(d < 0 ? c.wins : c.losses);
  }
  c.meanDifference = mean(differences);
  c.interval = bootstrapMeanInterval(differences, options.bootstrap);
  c.wilcoxon = wilcoxonSignedRank(differences, options.tieTolerance);
  return c;
}

}  // namespace ails::stats

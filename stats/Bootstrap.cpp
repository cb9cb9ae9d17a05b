#include "stats/Bootstrap.h"

#include "stats/SplitMix64.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ails::stats {

double quantileOfSorted(const std::vector<double>& sorted, double p) {
  const double position = p * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

Interval bootstrapMeanInterval(const std::vector<double>& values, const BootstrapOptions& options) {
  if (values.empty()) throw std::invalid_argument("bootstrap: no values");
  if (options.resamples < 1) throw std::invalid_argument("bootstrap: at least one resample is needed");
  if (!(options.confidence > 0 && options.confidence < 1))
    throw std::invalid_argument("bootstrap: the confidence must lie strictly between 0 and 1");
  SplitMix64 random(options.seed);
  const std::size_t n = values.size();
  std::vector<double> means(options.resamples);
  for (double& mean : means) {
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += values[random.below(n)];
    mean = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  const double tail = (1 - options.confidence) / 2;
  return {quantileOfSorted(means, tail), quantileOfSorted(means, 1 - tail)};
}

}  // namespace ails::stats

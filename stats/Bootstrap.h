#pragma once
// The percentile bootstrap confidence interval of a mean.

#include <cstdint>
#include <vector>

namespace ails::stats {

struct Interval {
  double low = 0, high = 0;
};

struct BootstrapOptions {
  int resamples = 10000;
  double confidence = 0.95;
  std::uint64_t seed = 1;  // the same seed and values give the same interval on every platform
};

// Draws `resamples` samples of values.size() with replacement, takes each one's
// mean, and returns the (1 - confidence) / 2 and (1 + confidence) / 2 quantiles
// of those means (linear interpolation between order statistics, Hyndman and
// Fan's type 7). Throws std::invalid_argument for no values or bad options.
Interval bootstrapMeanInterval(const std::vector<double>& values, const BootstrapOptions& options = {});

// The p-quantile of sorted values, type 7 as above; `sorted` must not be empty.
double quantileOfSorted(const std::vector<double>& sorted, double p);

}  // namespace ails::stats
